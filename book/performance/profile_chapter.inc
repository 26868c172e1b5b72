Run All of `B_multibody_drum.ipynb`, warm cache: 77.4 s under cProfile.

| phase | cumulative | share |
|---|---|---|
| all claims (`run_claims`) | 2.1 s | 3 % |
| sympy simplify (`simplify`) | 1.8 s | 2 % |
| scipy solve_ivp (`solve_ivp`) | 4.7 s | 6 % |
| matplotlib savefig (`savefig`) | 28.6 s | 37 % |
| figure cache (inclusive of misses) (`render`) | 31.7 s | 41 % |
| claim cache loads (`load`) | 0.0 s | 0 % |

brakelab functions with the largest cumulative time:

| function | cumulative | share |
|---|---|---|
| `brakelab/plots/render.py:132(savefig_bytes)` | 31.7 s | 41 % |
| `brakelab/plots/render.py:97(render)` | 31.7 s | 41 % |
| `brakelab/plots/mechanism.py:96(html_player)` | 24.7 s | 32 % |
| `brakelab/plots/show.py:13(figure)` | 15.6 s | 20 % |
| `brakelab/numeric/drum_brake.py:390(simulate)` | 5.4 s | 7 % |
| `brakelab/plots/mechanism.py:30(draw)` | 5.0 s | 6 % |
| `brakelab/numeric/engagement.py:167(effective_mass_for_contact)` | 4.7 s | 6 % |
| `brakelab/numeric/engagement.py:188(reach)` | 4.7 s | 6 % |
| `brakelab/numeric/compiled.py:257(integrate)` | 4.6 s | 6 % |
| `brakelab/numeric/engagement.py:191(f)` | 4.5 s | 6 % |
| `brakelab/numeric/solver_functions.py:82(step)` | 4.5 s | 6 % |
| `brakelab/numeric/solver_functions.py:74(_f)` | 4.5 s | 6 % |

Cells by wall time (executed in order in one process, profiled):

| cell | first line | wall |
|---|---|---|
| 48 | `# NBVAL_IGNORE_OUTPUT` | 24.66 s |
| 5 | `# NBVAL_IGNORE_OUTPUT` | 14.97 s |
| 21 | `from brakelab.report.targets import paper_value` | 4.75 s |
| 11 | `r4 = D.simulate(p)` | 3.95 s |
| 6 | `# NBVAL_IGNORE_OUTPUT` | 3.33 s |
| 1 | `from brakelab.symbolic import drum_brake as S` | 3.29 s |
| 7 | `# NBVAL_IGNORE_OUTPUT` | 2.78 s |
| 58 | `# NBVAL_IGNORE_OUTPUT` | 2.68 s |
