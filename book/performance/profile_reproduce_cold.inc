`brakelab reproduce --jobs 1`, empty cache: 294.7 s under cProfile.

| phase | cumulative | share |
|---|---|---|
| all claims (`run_claims`) | 293.3 s | 100 % |
| paper's drum (MBS): evidence (`evidence`) | 54.0 s | 18 % |
|   of it: MBS derivation + code generation (sympy) (`_generated`) | 0.1 s | 0 % |
|   of it: MBS simulations (the first of each variant derives) (`simulate`) | 54.3 s | 18 % |
| the 45K (MBS): evidence (`evidence`) | 107.7 s | 37 % |
| numba compile (first call of each kernel) (`_compile_for_args`) | 7.2 s | 2 % |
| sympy simplify (`simplify`) | 4.7 s | 2 % |
| scipy solve_ivp (`solve_ivp`) | 134.4 s | 46 % |
| matplotlib savefig (`savefig`) | 26.5 s | 9 % |
| figure cache (inclusive of misses) (`render`) | 27.3 s | 9 % |
| claim cache loads (`load`) | 0.0 s | 0 % |

brakelab functions with the largest cumulative time:

| function | cumulative | share |
|---|---|---|
| `brakelab/report/claims/paper_B_disc.py:91(table5)` | 112.5 s | 38 % |
| `brakelab/numeric/disc_brake_mbs.py:368(simulate)` | 110.0 s | 37 % |
| `brakelab/report/paper_B_shared.py:451(_dmbs)` | 107.7 s | 37 % |
| `brakelab/reproduction/disc_mbs_evidence.py:70(evidence)` | 107.7 s | 37 % |
| `brakelab/numeric/disc_brake_mbs.py:463(_integrate_scipy)` | 105.3 s | 36 % |
| `brakelab/numeric/compiled.py:462(import_source)` | 83.7 s | 28 % |
| `brakelab/report/claims/paper_B_drum_times.py:168(table3)` | 82.4 s | 28 % |
| `brakelab/numeric/compiled.py:530(integrate)` | 60.6 s | 21 % |
| `brakelab/reproduction/disc_mbs_evidence.py:62(what_it_takes_rows)` | 58.4 s | 20 % |
| `brakelab/reproduction/disc_mbs_what_it_takes.py:39(what_it_takes)` | 58.4 s | 20 % |
| `brakelab/reproduction/disc_mbs_what_it_takes.py:54(fn)` | 58.4 s | 20 % |
| `brakelab/numeric/compiled.py:421(solver)` | 57.9 s | 20 % |
