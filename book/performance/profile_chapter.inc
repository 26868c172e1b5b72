Run All of `B_multibody_drum.ipynb`, warm cache: 26.5 s under cProfile.

| phase | cumulative | share |
|---|---|---|
| all claims (`run_claims`) | 1.0 s | 4 % |
| figure cache (inclusive of misses) (`render`) | 1.2 s | 4 % |
| claim cache loads (`load`) | 0.0 s | 0 % |

brakelab functions with the largest cumulative time:

| function | cumulative | share |
|---|---|---|
| `brakelab/plots/mechanism.py:96(html_player)` | 4.8 s | 18 % |
| `brakelab/numeric/drum_brake.py:390(simulate)` | 4.3 s | 16 % |
| `brakelab/numeric/compiled.py:257(integrate)` | 3.7 s | 14 % |
| `brakelab/numeric/drum_brake.py:489(_integrate_compiled)` | 3.5 s | 13 % |
| `brakelab/params.py:282(load_table)` | 3.1 s | 12 % |
| `brakelab/params.py:259(read_value)` | 3.1 s | 12 % |
| `brakelab/params.py:198(convert)` | 3.1 s | 12 % |
| `brakelab/numeric/brake_common.py:93(case)` | 3.1 s | 12 % |
| `brakelab/numeric/brake_common.py:82(_load_case)` | 3.1 s | 12 % |
| `brakelab/units.py:101(to_unit)` | 3.1 s | 12 % |
| `brakelab/numeric/drum_brake.py:118(case)` | 2.9 s | 11 % |
| `brakelab/numeric/brake_common.py:75(brake_params)` | 2.9 s | 11 % |

Cells by wall time (executed in order in one process, profiled):

| cell | first line | wall |
|---|---|---|
| 5 | `# NBVAL_IGNORE_OUTPUT` | 9.46 s |
| 48 | `# NBVAL_IGNORE_OUTPUT` | 4.83 s |
| 11 | `r4 = D.simulate(p)` | 3.15 s |
| 58 | `# NBVAL_IGNORE_OUTPUT` | 1.45 s |
| 1 | `from brakelab.symbolic import drum_brake as S` | 1.30 s |
| 56 | `import tempfile, pathlib` | 1.03 s |
| 6 | `# NBVAL_IGNORE_OUTPUT` | 0.88 s |
| 37 | `# NBVAL_IGNORE_OUTPUT` | 0.74 s |
