| quantity | model | range | wall time | exponent b (time ~ x^b) |
|---|---|---|---|---|
| simulated duration | TKT-300, Table 4 case, compiled | 0.05-1.6 s | 1-23 ms | 0.94 |
| simulated duration | TKT-300, Table 4 case, scipy | 0.05-1.6 s | 51-203 ms | 0.40 |
| simulated duration | paper A, standard | 0.375-6 s | 23-238 ms | 0.87 |
| simulated duration | paper A, differential | 0.75-12 s | 134-775 ms | 0.63 |
| contact stiffness k | TKT-300 brakelab compiled | 3.5e+07-3.5e+11 N/m^1.5 | 1-15 ms | 0.32 |
| contact stiffness k | TKT-300 brakelab scipy | 3.5e+07-3.5e+11 N/m^1.5 | 18-529 ms | 0.39 |
| contact stiffness k | TKT-300 hand RK45 | 3.5e+07-3.5e+11 N/m^1.5 | 26-424 ms | 0.31 |
| sweep points | Fig. 9 serial | 1-16 points | 3-86 ms | 1.14 |
| sweep points | Fig. 9 pool of 2 | 1-16 points | 8-65 ms | 0.71 |
| contact points | SIME 45K compiled | 2-4 points | 16-16 ms | -0.04 |
| contact points | SIME 45K scipy | 2-4 points | 102-108 ms | 0.09 |
| contact points | TKT-300 multibody compiled | 2-18 points | 24-38 ms | 0.22 |
| contact points | TKT-300 multibody scipy | 2-18 points | 765-2575 ms | 0.53 |

Measured by `benchmarks/growth.py` on 2 CPUs, Python 3.11.7, load average 2.71 before and 3.28 after; took 19 s.
