Speed targets (issue 14), each against its limit or its peer in the same run:

| target | figure | measured | limit | |
|---|---|---|---|---|
| slider move -> updated plot in the DOM, JupyterLab in Chromium | `A_differential_brake.ipynb::widget0` | 386.300 ms | 100.000 ms | **missed** |
| slider move -> updated plot in the DOM, JupyterLab in Chromium | `B_closed_form.ipynb::widget0` | 809.500 ms | 100.000 ms | **missed** |
| slider move -> updated plot in the DOM, JupyterLab in Chromium | `B_multibody_disc.ipynb::widget0` | 106.200 ms | 100.000 ms | **missed** |
| slider move -> updated plot in the DOM, JupyterLab in Chromium | `B_multibody_drum.ipynb::widget0` | 75.100 ms | 100.000 ms | met |
| one slider move in-process (solve, draw, encode) | `test_move[closed_form]` | 50.281 ms | 100.000 ms | met |
| one slider move in-process (solve, draw, encode) | `test_move[disc]` | 16.638 ms | 100.000 ms | met |
| one slider move in-process (solve, draw, encode) | `test_move[drum]` | 11.067 ms | 100.000 ms | met |
| one slider move in-process (solve, draw, encode) | `test_move[paper_A]` | 110.423 ms | 100.000 ms | **missed** |
| paper A panel: solve | `test_solve[paper_A]` | 85.811 ms | 20.000 ms | **missed** |
| paper A panel: draw | `test_draw[paper_A]` | 7.407 ms | 30.000 ms | met |
| Run All of a chapter, warm cache | `test_run_all_cold_then_warm[A_differential_brake]` vs peer `test_run_all_floor` 2050.743 ms | 5294.764 ms | 10.00 s | met |
| Run All of a chapter, warm cache | `test_run_all_cold_then_warm[B_closed_form]` vs peer `test_run_all_floor` 2050.743 ms | 6127.960 ms | 10.00 s | met |
| Run All of a chapter, warm cache | `test_run_all_cold_then_warm[B_multibody_disc]` vs peer `test_run_all_floor` 2050.743 ms | 4024.795 ms | 10.00 s | met |
| Run All of a chapter, warm cache | `test_run_all_cold_then_warm[B_multibody_drum]` vs peer `test_run_all_floor` 2050.743 ms | 5499.057 ms | 10.00 s | met |
| brakelab reproduce, warm cache | `test_reproduce_warm` vs peer `test_reproduce_warm_floor` 1541.350 ms | 1860.247 ms | 10.00 s | met |
| brakelab reproduce, cold cache | `test_reproduce_cold` vs peer `test_reproduce_warm` 1860.247 ms | 155.13 s | 60.00 s | **missed** |
| TKT-300 braking >= 10x faster than the hand-written RK45 | `test_drum_solve_brakelab` 19.442 ms vs peer `test_drum_solve_hand_rk45` 580.457 ms | 29.9x | >= 10x | met |
| brakelab simulate drum-brake --json <= 1.5x importing numpy + scipy + matplotlib | `test_startup_brakelab` 1282.476 ms vs peer `test_startup_imports` 906.406 ms | 1.41x | <= 1.5x | met |

Slider panels, one move:

| panel | solve | draw | encode | move (in-process) |
|---|---|---|---|---|
| closed_form | 0.38 us | 38.227 ms | 11.882 ms | 50.281 ms |
| disc | 7.908 ms | 2.402 ms | 5.168 ms | 16.638 ms |
| drum | 1.851 ms | 2.275 ms | 6.119 ms | 11.067 ms |
| paper_A | 85.811 ms | 7.407 ms | 13.374 ms | 110.423 ms |

In JupyterLab in headless Chromium (tests/browser/test_browser_lab.py): slider released -> new figure in the DOM, and the split the panel reported for that move (transfer and paint = the rest):

| panel | in the DOM | solve | redraw | draw | encode | transfer + paint |
|---|---|---|---|---|---|---|
| A_differential_brake.ipynb::widget0 | 386.300 ms | 279.000 ms | 7.000 ms | 20.000 ms | 40.000 ms | 40.300 ms |
| B_closed_form.ipynb::widget0 | 809.500 ms | 0.00 us | 232.000 ms | 514.000 ms | 58.000 ms | 5.500 ms |
| B_multibody_disc.ipynb::widget0 | 106.200 ms | 37.000 ms | 2.000 ms | 3.000 ms | 20.000 ms | 44.200 ms |
| B_multibody_drum.ipynb::widget0 | 75.100 ms | 4.000 ms | 1.000 ms | 4.000 ms | 17.000 ms | 49.100 ms |

Every benchmark (median):

| benchmark | median |
|---|---|
| `bench_brakes::test_fig9_sweep` | 21.657 ms |
| `bench_brakes::test_tkt300_table4_braking` | 14.424 ms |
| `bench_brakes::test_widget_update` | 2.239 ms |
| `bench_car::test_rhs_generated` | 2.64 us |
| `bench_car::test_rhs_hand_written` | 2.71 us |
| `bench_car::test_simulate_differential_compressible` | 859.822 ms |
| `bench_car::test_simulate_differential_steady` | 183.577 ms |
| `bench_car::test_simulate_standard` | 261.607 ms |
| `bench_car::test_widget_figure` | 356.105 ms |
| `bench_car::test_widget_update` | 165.555 ms |
| `bench_chapters::test_run_all_cold_then_warm[A_differential_brake]` | 5294.764 ms |
| `bench_chapters::test_run_all_cold_then_warm[B_closed_form]` | 6127.960 ms |
| `bench_chapters::test_run_all_cold_then_warm[B_multibody_disc]` | 4024.795 ms |
| `bench_chapters::test_run_all_cold_then_warm[B_multibody_drum]` | 5499.057 ms |
| `bench_chapters::test_run_all_floor` | 2050.743 ms |
| `bench_closed_form::test_braking_time_scalar` | 28.48 us |
| `bench_closed_form::test_braking_time_vector_1e5` | 278.20 us |
| `bench_closed_form::test_derivations_cold` | 181.395 ms |
| `bench_closed_form::test_widget_update` | 54.219 ms |
| `bench_codegen::test_car_derivation_only_cached` | 852.55 us |
| `bench_codegen::test_car_derivation_only_cold` | 727.300 ms |
| `bench_codegen::test_derive_and_codegen_cached[car]` | 6.913 ms |
| `bench_codegen::test_derive_and_codegen_cached[disc]` | 14.102 ms |
| `bench_codegen::test_derive_and_codegen_cached[drum]` | 7.248 ms |
| `bench_codegen::test_derive_and_codegen_cold[car]` | 596.885 ms |
| `bench_codegen::test_derive_and_codegen_cold[disc]` | 2650.647 ms |
| `bench_codegen::test_derive_and_codegen_cold[drum]` | 5525.816 ms |
| `bench_codegen::test_drum_derivation_only_cached` | 300.35 us |
| `bench_codegen::test_drum_derivation_only_cold` | 5272.925 ms |
| `bench_models::test_fig9_sweep_fine` | 62.733 ms |
| `bench_models::test_fig9_sweep_paper_gaps` | 15.186 ms |
| `bench_models::test_jac_drum_tkt300` | 15.95 us |
| `bench_models::test_rhs_car_compressible` | 3.44 us |
| `bench_models::test_rhs_car_standard` | 2.62 us |
| `bench_models::test_rhs_drum_tkt300` | 6.57 us |
| `bench_models::test_sim_car_differential` | 599.814 ms |
| `bench_models::test_sim_car_standard` | 233.965 ms |
| `bench_models::test_sim_disc_brake` | 11.869 ms |
| `bench_models::test_sim_disc_brake_scipy` | 75.452 ms |
| `bench_models::test_sim_drum_brake` | 10.509 ms |
| `bench_models::test_sim_drum_brake_scipy` | 99.241 ms |
| `bench_models::test_sim_drum_brake_thruster` | 10.588 ms |
| `bench_models::test_widget_car` | 166.018 ms |
| `bench_models::test_widget_car_plot_only` | 624.163 ms |
| `bench_models::test_widget_car_reused_figure` | 215.748 ms |
| `bench_models::test_widget_car_solve_only` | 189.841 ms |
| `bench_models::test_widget_drum` | 20.411 ms |
| `bench_models::test_widget_drum_plot_only` | 264.089 ms |
| `bench_models::test_widget_drum_reused_figure` | 106.202 ms |
| `bench_models::test_widget_drum_solve_only` | 1.777 ms |
| `bench_reproduce::test_reproduce_cold` | 155.13 s |
| `bench_reproduce::test_reproduce_warm` | 1860.247 ms |
| `bench_reproduce::test_reproduce_warm_floor` | 1541.350 ms |
| `bench_studies::test_study_dask_local_cluster` | 99.414 ms |
| `bench_studies::test_study_local_pool` | 42.739 ms |
| `bench_studies::test_study_serial` | 34.858 ms |
| `bench_widgets::test_draw[closed_form]` | 38.227 ms |
| `bench_widgets::test_draw[disc]` | 2.402 ms |
| `bench_widgets::test_draw[drum]` | 2.275 ms |
| `bench_widgets::test_draw[paper_A]` | 7.407 ms |
| `bench_widgets::test_encode[closed_form]` | 11.882 ms |
| `bench_widgets::test_encode[disc]` | 5.168 ms |
| `bench_widgets::test_encode[drum]` | 6.119 ms |
| `bench_widgets::test_encode[paper_A]` | 13.374 ms |
| `bench_widgets::test_move[closed_form]` | 50.281 ms |
| `bench_widgets::test_move[disc]` | 16.638 ms |
| `bench_widgets::test_move[drum]` | 11.067 ms |
| `bench_widgets::test_move[paper_A]` | 110.423 ms |
| `bench_widgets::test_solve[closed_form]` | 0.38 us |
| `bench_widgets::test_solve[disc]` | 7.908 ms |
| `bench_widgets::test_solve[drum]` | 1.851 ms |
| `bench_widgets::test_solve[paper_A]` | 85.811 ms |
| `browser::A_differential_brake.ipynb::widget0` | 386.300 ms |
| `browser::B_closed_form.ipynb::widget0` | 809.500 ms |
| `browser::B_multibody_disc.ipynb::widget0` | 106.200 ms |
| `browser::B_multibody_drum.ipynb::widget0` | 75.100 ms |

Peers (median, and the ratio to brakelab in the same group; > 1 is slower):

| group | version | median | x brakelab |
|---|---|---|---|
| TKT-300 solve | `test_drum_solve_brakelab` | 19.442 ms | 1.00 |
| TKT-300 solve | `test_drum_solve_brakelab_scipy` | 190.676 ms | 9.81 |
| TKT-300 solve | `test_drum_solve_hand_rk45` | 580.457 ms | 29.86 |
| paper A rhs | `test_car_rhs[hand-written numpy]` | 2.09 us | 0.78 |
| paper A rhs | `test_car_rhs[brakelab]` | 2.68 us | 1.00 |
| paper A rhs | `test_car_rhs[pydy cython]` | 7.88 us | 2.94 |
| paper A rhs | `test_car_rhs[pydy lambdify]` | 13.28 us | 4.95 |
| paper A solve | `test_car_solve[hand-written numpy]` | 106.723 ms | 0.86 |
| paper A solve | `test_car_solve[brakelab]` | 124.060 ms | 1.00 |
| paper A solve | `test_car_solve_pydy_integrate[lambdify]` | 138.479 ms | 1.12 |
| paper A solve | `test_car_solve_pydy_integrate[cython]` | 149.193 ms | 1.20 |
| paper A solve | `test_car_solve[pydy cython]` | 314.588 ms | 2.54 |
| paper A solve | `test_car_solve[pydy lambdify]` | 359.207 ms | 2.90 |
| paper A solve | `test_car_solve_brakelab_simulate` | 396.261 ms | 3.19 |
| start-up | `test_startup_imports` | 906.406 ms | 0.71 |
| start-up | `test_startup_brakelab` | 1282.476 ms | 1.00 |

Baseline taken with `benchmarks/run.py --save-baseline` on 2 CPUs (Python 3.11.7), load average 0.24 before and 0.89 after (the machine is shared: the ratios to a peer in the same run are what to compare).
