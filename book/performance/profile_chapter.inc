Run All of `B_multibody_drum.ipynb`, warm cache: 8.1 s under cProfile.

| phase | cumulative | share |
|---|---|---|
| all claims (`run_claims`) | 0.2 s | 2 % |
|   of it: MBS derivation + code generation (sympy) (`_generated`) | 0.0 s | 0 % |
|   of it: MBS simulations (the first of each variant derives) (`simulate`) | 0.1 s | 1 % |
| numba compile (first call of each kernel) (`_compile_for_args`) | 0.5 s | 6 % |
| matplotlib savefig (`savefig`) | 1.9 s | 23 % |
| figure cache (inclusive of misses) (`render`) | 2.3 s | 28 % |
| claim cache loads (`load`) | 0.0 s | 0 % |

brakelab functions with the largest cumulative time:

| function | cumulative | share |
|---|---|---|
| `brakelab/plots/render.py:132(savefig_bytes)` | 2.3 s | 28 % |
| `brakelab/plots/render.py:97(render)` | 2.3 s | 28 % |
| `brakelab/plots/show.py:13(figure)` | 2.2 s | 27 % |
| `brakelab/numeric/drum_brake.py:391(simulate)` | 1.0 s | 12 % |
| `brakelab/plots/mechanism.py:114(html_player)` | 1.0 s | 12 % |
| `brakelab/numeric/compiled.py:338(integrate)` | 0.9 s | 11 % |
| `brakelab/numeric/drum_brake.py:490(_integrate_compiled)` | 0.8 s | 10 % |
| `brakelab/widgets/brakes.py:81(drum_widget)` | 0.6 s | 7 % |
| `brakelab/plots/mechanism.py:45(draw)` | 0.5 s | 7 % |
| `brakelab/plots/render.py:75(figure_key)` | 0.4 s | 5 % |
| `brakelab/numeric/compiled.py:275(solver)` | 0.3 s | 4 % |
| `brakelab/numeric/compiled.py:288(_module)` | 0.3 s | 4 % |

Cells by wall time (executed in order in one process, profiled):

| cell | first line | wall |
|---|---|---|
| 5 | `from brakelab.numeric import drum_brake as D` | 2.01 s |
| 51 | `from IPython.display import HTML` | 1.07 s |
| 11 | `r4 = D.simulate(p)` | 0.72 s |
| 61 | `from brakelab.widgets.brakes import drum_widget` | 0.58 s |
| 1 | `from brakelab.symbolic import drum_brake as S` | 0.51 s |
| 37 | `from brakelab.numeric import disc_brake as DB` | 0.49 s |
| 13 | `from brakelab.plots import drum_brake as P` | 0.45 s |
| 15 | `from brakelab.plots import drum_brake as P` | 0.28 s |
