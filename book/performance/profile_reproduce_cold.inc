`brakelab reproduce --jobs 1`, empty cache: 307.5 s under cProfile.

| phase | cumulative | share |
|---|---|---|
| all claims (`run_claims`) | 306.8 s | 100 % |
| paper's drum (MBS): evidence (`evidence`) | 112.8 s | 37 % |
|   of it: MBS derivation + code generation (sympy) (`_generated`) | 59.8 s | 19 % |
|   of it: MBS simulations (the first of each variant derives) (`simulate`) | 89.9 s | 29 % |
| the 45K (MBS): evidence (`evidence`) | 100.9 s | 33 % |
| numba compile (first call of each kernel) (`_compile_for_args`) | 81.0 s | 26 % |
| sympy simplify (`simplify`) | 23.3 s | 8 % |
| scipy solve_ivp (`solve_ivp`) | 80.0 s | 26 % |
| matplotlib savefig (`savefig`) | 11.6 s | 4 % |
| figure cache (inclusive of misses) (`render`) | 12.0 s | 4 % |
| claim cache loads (`load`) | 0.0 s | 0 % |

brakelab functions with the largest cumulative time:

| function | cumulative | share |
|---|---|---|
| `brakelab/report/claims/paper_B_dynamic.py:538(table3)` | 140.7 s | 46 % |
| `brakelab/report/claims/paper_B_dynamic.py:1086(table5)` | 113.3 s | 37 % |
| `brakelab/report/claims/paper_B_dynamic.py:101(_mbs_reading)` | 112.8 s | 37 % |
| `brakelab/report/claims/paper_B_dynamic.py:95(_mbs)` | 112.8 s | 37 % |
| `brakelab/numeric/drum_brake_mbs.py:1208(evidence)` | 112.8 s | 37 % |
| `brakelab/report/claims/paper_B_dynamic.py:242(_dmbs)` | 100.9 s | 33 % |
| `brakelab/numeric/disc_brake_mbs.py:750(evidence)` | 100.9 s | 33 % |
| `brakelab/numeric/disc_brake_mbs.py:297(simulate)` | 100.9 s | 33 % |
| `brakelab/numeric/drum_brake_mbs.py:405(simulate)` | 89.9 s | 29 % |
| `brakelab/numeric/disc_brake_mbs.py:407(_integrate_scipy)` | 68.4 s | 22 % |
| `brakelab/numeric/drum_brake_mbs.py:167(_generated)` | 59.8 s | 19 % |
| `brakelab/numeric/drum_brake_mbs.py:196(_generated_variant)` | 59.6 s | 19 % |
