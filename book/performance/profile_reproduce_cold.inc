`brakelab reproduce`, empty cache: 528.4 s under cProfile.

| phase | cumulative | share |
|---|---|---|
| all claims (`run_claims`) | 527.8 s | 100 % |
| paper's drum (MBS): evidence (`evidence`) | 406.7 s | 77 % |
|   of it: MBS derivation + code generation (sympy) (`_generated`) | 263.9 s | 50 % |
|   of it: MBS simulations (the first of each variant derives) (`simulate`) | 246.1 s | 47 % |
| sympy simplify (`simplify`) | 118.0 s | 22 % |
| scipy solve_ivp (`solve_ivp`) | 125.1 s | 24 % |
| matplotlib savefig (`savefig`) | 23.9 s | 5 % |

brakelab functions with the largest cumulative time:

| function | cumulative | share |
|---|---|---|
| `brakelab/report/claims/paper_B_dynamic.py:450(table3)` | 442.8 s | 84 % |
| `brakelab/report/claims/paper_B_dynamic.py:97(_mbs_reading)` | 406.7 s | 77 % |
| `brakelab/report/claims/paper_B_dynamic.py:91(_mbs)` | 406.7 s | 77 % |
| `brakelab/numeric/drum_brake_mbs.py:1075(evidence)` | 406.7 s | 77 % |
| `brakelab/numeric/drum_brake_mbs.py:140(_generated)` | 263.9 s | 50 % |
| `brakelab/numeric/drum_brake_mbs.py:347(simulate)` | 246.1 s | 47 % |
| `brakelab/numeric/drum_brake_mbs.py:238(static_state)` | 190.1 s | 36 % |
| `brakelab/symbolic/drum_brake_mbs.py:346(fused)` | 177.0 s | 34 % |
| `brakelab/numeric/drum_brake_mbs.py:698(identification_targets)` | 160.4 s | 30 % |
| `brakelab/numeric/drum_brake_mbs.py:690(spring_relaxation)` | 160.4 s | 30 % |
| `brakelab/numeric/drum_brake_mbs.py:891(run)` | 114.4 s | 22 % |
| `brakelab/numeric/drum_brake_mbs.py:886(_run)` | 114.4 s | 22 % |
