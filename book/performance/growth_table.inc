| quantity | model | range | wall time | exponent b (time ~ x^b) |
|---|---|---|---|---|
| simulated duration | TKT-300, Table 4 case, compiled | 0.05-1.6 s | 1-6 ms | 0.48 |
| simulated duration | TKT-300, Table 4 case, scipy | 0.05-1.6 s | 17-72 ms | 0.41 |
| simulated duration | paper A, standard | 0.375-6 s | 1-3 ms | 0.44 |
| simulated duration | paper A, differential | 0.75-12 s | 89-361 ms | 0.51 |
| contact stiffness k | TKT-300 brakelab compiled | 3.5e+07-3.5e+11 N/m^1.5 | 1-7 ms | 0.22 |
| contact stiffness k | TKT-300 brakelab scipy | 3.5e+07-3.5e+11 N/m^1.5 | 11-259 ms | 0.38 |
| contact stiffness k | TKT-300 hand RK45 | 3.5e+07-3.5e+11 N/m^1.5 | 9-196 ms | 0.36 |
| sweep points | Fig. 9 serial | 1-16 points | 4-39 ms | 0.87 |
| sweep points | Fig. 9 pool of 2 | 1-16 points | 4-27 ms | 0.74 |
| contact points | SIME 45K compiled | 2-4 points | 8-7 ms | -0.14 |
| contact points | SIME 45K scipy | 2-4 points | 48-47 ms | -0.03 |
| contact points | TKT-300 multibody compiled | 2-18 points | 7-17 ms | 0.40 |
| contact points | TKT-300 multibody scipy | 2-18 points | 890-10994 ms | 1.15 |

Measured by `benchmarks/growth.py` on 2 CPUs, Python 3.11.7, load average 0.14 before and 0.84 after; took 100 s.
