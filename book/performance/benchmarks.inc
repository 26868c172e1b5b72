Speed targets (issue 14), each against its limit or its peer in the same run:

| target | figure | measured | limit | |
|---|---|---|---|---|
| slider move -> updated plot in the DOM, JupyterLab in Chromium | `A_differential_brake.ipynb::widget0` | 83.800 ms | 100.000 ms | met |
| slider move -> updated plot in the DOM, JupyterLab in Chromium | `B_closed_form.ipynb::widget0` | 65.300 ms | 100.000 ms | met |
| slider move -> updated plot in the DOM, JupyterLab in Chromium | `B_multibody_disc.ipynb::widget0` | 44.500 ms | 100.000 ms | met |
| slider move -> updated plot in the DOM, JupyterLab in Chromium | `B_multibody_drum.ipynb::widget0` | 45.800 ms | 100.000 ms | met |
| one slider move in-process (solve, draw, encode) | `test_move[closed_form]` | 4.572 ms | 100.000 ms | met |
| one slider move in-process (solve, draw, encode) | `test_move[disc]` | 12.857 ms | 100.000 ms | met |
| one slider move in-process (solve, draw, encode) | `test_move[drum]` | 7.996 ms | 100.000 ms | met |
| one slider move in-process (solve, draw, encode) | `test_move[paper_A]` | 19.025 ms | 100.000 ms | met |
| paper A panel: solve | `test_solve[paper_A]` | 3.436 ms | 20.000 ms | met |
| paper A panel: draw | `test_draw[paper_A]` | 7.636 ms | 30.000 ms | met |
| Run All of a chapter, warm cache | `test_run_all_cold_then_warm[A_differential_brake]` vs peer `test_run_all_floor` 2341.039 ms | 5857.242 ms | 10.00 s | met |
| Run All of a chapter, warm cache | `test_run_all_cold_then_warm[B_closed_form]` vs peer `test_run_all_floor` 2341.039 ms | 6000.903 ms | 10.00 s | met |
| Run All of a chapter, warm cache | `test_run_all_cold_then_warm[B_multibody_disc]` vs peer `test_run_all_floor` 2341.039 ms | 5177.035 ms | 10.00 s | met |
| Run All of a chapter, warm cache | `test_run_all_cold_then_warm[B_multibody_drum]` vs peer `test_run_all_floor` 2341.039 ms | 5689.094 ms | 10.00 s | met |
| brakelab reproduce, warm cache | `test_reproduce_warm` vs peer `test_reproduce_warm_floor` 1469.798 ms | 1591.506 ms | 10.00 s | met |
| brakelab reproduce, cold cache | `test_reproduce_cold` vs peer `test_reproduce_warm` 1591.506 ms | 97.83 s | 60.00 s | **missed** |
| TKT-300 braking >= 10x faster than the hand-written RK45 | `test_drum_solve_brakelab` 6.407 ms vs peer `test_drum_solve_hand_rk45` 194.418 ms | 30.3x | >= 10x | met |
| multibody TKT-300 braking >= 10x faster than the PyDy-like Kane/RK45 peer | `test_mbs_solve_brakelab` 11.333 ms vs peer `test_mbs_solve_kane_rk45` 1461.518 ms | 129.0x | >= 10x | met |
| brakelab simulate drum-brake --json <= 1.5x importing numpy + scipy + matplotlib | `test_startup_brakelab` 840.312 ms vs peer `test_startup_imports` 789.210 ms | 1.06x | <= 1.5x | met |

Slider panels, one move:

| panel | solve | draw | encode | move (in-process) |
|---|---|---|---|---|
| closed_form | 0.31 us | 2.870 ms | 1.679 ms | 4.572 ms |
| disc | 7.974 ms | 2.254 ms | 2.265 ms | 12.857 ms |
| drum | 1.833 ms | 2.313 ms | 3.243 ms | 7.996 ms |
| paper_A | 3.436 ms | 7.636 ms | 6.689 ms | 19.025 ms |

In JupyterLab in headless Chromium (tests/browser/test_browser_lab.py): slider moved -> new figure in the DOM (median of the moves), the split the panel reported for that move, and the stages the page and the kernel's messages show (medians each; to kernel: the pointer event to the kernel starting on the value; kernel: until it sent the figure; from kernel: the figure's way to the page; widget: into the `<img>`; decode: until it loaded):

| panel | in the DOM | solve | redraw | draw | encode | to kernel | kernel | from kernel | widget | decode |
|---|---|---|---|---|---|---|---|---|---|---|
| A_differential_brake.ipynb::widget0 | 83.800 ms | 8.000 ms | 4.000 ms | 11.000 ms | 11.000 ms | - | - | - | - | - |
| B_closed_form.ipynb::widget0 | 65.300 ms | 0.00 us | 2.000 ms | 8.000 ms | 6.000 ms | - | - | - | - | - |
| B_multibody_disc.ipynb::widget0 | 44.500 ms | 13.000 ms | 2.000 ms | 4.000 ms | 3.000 ms | - | - | - | - | - |
| B_multibody_drum.ipynb::widget0 | 45.800 ms | 4.000 ms | 1.000 ms | 4.000 ms | 5.000 ms | - | - | - | - | - |

Every benchmark (median):

| benchmark | median |
|---|---|
| `bench_brakes::test_fig9_sweep` | 9.194 ms |
| `bench_brakes::test_tkt300_table4_braking` | 6.564 ms |
| `bench_brakes::test_widget_update` | 1.699 ms |
| `bench_car::test_rhs_generated` | 2.61 us |
| `bench_car::test_rhs_hand_written` | 2.69 us |
| `bench_car::test_simulate_differential_compressible` | 515.791 ms |
| `bench_car::test_simulate_differential_steady` | 2.801 ms |
| `bench_car::test_simulate_standard` | 4.236 ms |
| `bench_car::test_widget_figure` | 215.645 ms |
| `bench_car::test_widget_update` | 3.118 ms |
| `bench_chapters::test_run_all_cold_then_warm[A_differential_brake]` | 5857.242 ms |
| `bench_chapters::test_run_all_cold_then_warm[B_closed_form]` | 6000.903 ms |
| `bench_chapters::test_run_all_cold_then_warm[B_multibody_disc]` | 5177.035 ms |
| `bench_chapters::test_run_all_cold_then_warm[B_multibody_drum]` | 5689.094 ms |
| `bench_chapters::test_run_all_floor` | 2341.039 ms |
| `bench_closed_form::test_braking_time_scalar` | 20.83 us |
| `bench_closed_form::test_braking_time_vector_1e5` | 225.12 us |
| `bench_closed_form::test_derivations_cold` | 117.281 ms |
| `bench_closed_form::test_widget_update` | 8.589 ms |
| `bench_codegen::test_car_derivation_only_cached` | 997.23 us |
| `bench_codegen::test_car_derivation_only_cold` | 422.109 ms |
| `bench_codegen::test_derive_and_codegen_cached[car]` | 6.063 ms |
| `bench_codegen::test_derive_and_codegen_cached[disc]` | 7.272 ms |
| `bench_codegen::test_derive_and_codegen_cached[drum]` | 12.918 ms |
| `bench_codegen::test_derive_and_codegen_cold[car]` | 557.289 ms |
| `bench_codegen::test_derive_and_codegen_cold[disc]` | 2362.166 ms |
| `bench_codegen::test_derive_and_codegen_cold[drum]` | 5132.558 ms |
| `bench_codegen::test_drum_derivation_only_cached` | 342.77 us |
| `bench_codegen::test_drum_derivation_only_cold` | 4244.648 ms |
| `bench_models::test_fig9_sweep_fine` | 36.067 ms |
| `bench_models::test_fig9_sweep_paper_gaps` | 9.954 ms |
| `bench_models::test_jac_drum_tkt300` | 15.31 us |
| `bench_models::test_rhs_car_compressible` | 3.43 us |
| `bench_models::test_rhs_car_standard` | 2.63 us |
| `bench_models::test_rhs_drum_tkt300` | 6.44 us |
| `bench_models::test_sim_car_differential` | 390.249 ms |
| `bench_models::test_sim_car_standard` | 3.239 ms |
| `bench_models::test_sim_disc_brake` | 7.510 ms |
| `bench_models::test_sim_disc_brake_mbs_case4_compiled` | 29.949 ms |
| `bench_models::test_sim_disc_brake_mbs_case4_scipy` | 910.737 ms |
| `bench_models::test_sim_disc_brake_mbs_compiled` | 347.501 ms |
| `bench_models::test_sim_disc_brake_mbs_scipy` | 768.283 ms |
| `bench_models::test_sim_disc_brake_scipy` | 48.268 ms |
| `bench_models::test_sim_drum_brake` | 6.376 ms |
| `bench_models::test_sim_drum_brake_mbs` | 92.644 ms |
| `bench_models::test_sim_drum_brake_mbs_scipy` | 1220.742 ms |
| `bench_models::test_sim_drum_brake_scipy` | 65.010 ms |
| `bench_models::test_sim_drum_brake_thruster` | 6.540 ms |
| `bench_models::test_widget_car` | 17.927 ms |
| `bench_models::test_widget_car_plot_only` | 412.358 ms |
| `bench_models::test_widget_car_reused_figure` | 215.748 ms |
| `bench_models::test_widget_car_solve_only` | 3.284 ms |
| `bench_models::test_widget_drum` | 9.061 ms |
| `bench_models::test_widget_drum_mbs` | 21.794 ms |
| `bench_models::test_widget_drum_mbs_solve_only` | 14.523 ms |
| `bench_models::test_widget_drum_plot_only` | 150.397 ms |
| `bench_models::test_widget_drum_reused_figure` | 106.202 ms |
| `bench_models::test_widget_drum_solve_only` | 2.382 ms |
| `bench_reproduce::test_reproduce_cold` | 97.83 s |
| `bench_reproduce::test_reproduce_cold_one_process` | 137.37 s |
| `bench_reproduce::test_reproduce_warm` | 1591.506 ms |
| `bench_reproduce::test_reproduce_warm_floor` | 1469.798 ms |
| `bench_studies::test_study_dask_local_cluster` | 62.549 ms |
| `bench_studies::test_study_local_pool` | 31.191 ms |
| `bench_studies::test_study_serial` | 36.176 ms |
| `bench_widgets::test_draw[closed_form]` | 2.870 ms |
| `bench_widgets::test_draw[disc]` | 2.254 ms |
| `bench_widgets::test_draw[drum]` | 2.313 ms |
| `bench_widgets::test_draw[paper_A]` | 7.636 ms |
| `bench_widgets::test_encode[closed_form]` | 1.679 ms |
| `bench_widgets::test_encode[disc]` | 2.265 ms |
| `bench_widgets::test_encode[drum]` | 3.243 ms |
| `bench_widgets::test_encode[paper_A]` | 6.689 ms |
| `bench_widgets::test_move[closed_form]` | 4.572 ms |
| `bench_widgets::test_move[disc]` | 12.857 ms |
| `bench_widgets::test_move[drum]` | 7.996 ms |
| `bench_widgets::test_move[paper_A]` | 19.025 ms |
| `bench_widgets::test_solve[closed_form]` | 0.31 us |
| `bench_widgets::test_solve[disc]` | 7.974 ms |
| `bench_widgets::test_solve[drum]` | 1.833 ms |
| `bench_widgets::test_solve[paper_A]` | 3.436 ms |
| `browser::A_differential_brake.ipynb::widget0` | 83.800 ms |
| `browser::B_closed_form.ipynb::widget0` | 65.300 ms |
| `browser::B_multibody_disc.ipynb::widget0` | 44.500 ms |
| `browser::B_multibody_drum.ipynb::widget0` | 45.800 ms |

Peers (median, and the ratio to brakelab in the same group; > 1 is slower):

| group | version | median | x brakelab |
|---|---|---|---|
| TKT-300 multibody solve | `test_mbs_solve_brakelab` | 11.333 ms | 1.00 |
| TKT-300 multibody solve | `test_mbs_solve_brakelab_scipy` | 254.930 ms | 22.49 |
| TKT-300 multibody solve | `test_mbs_solve_kane_rk45` | 1461.518 ms | 128.96 |
| TKT-300 solve | `test_drum_solve_brakelab` | 6.407 ms | 1.00 |
| TKT-300 solve | `test_drum_solve_brakelab_scipy` | 65.609 ms | 10.24 |
| TKT-300 solve | `test_drum_solve_hand_rk45` | 194.418 ms | 30.35 |
| paper A braking to the stop (standard, rtol 1e-8) | `test_braking[brakelab]` | 2.242 ms | 1.00 |
| paper A braking to the stop (standard, rtol 1e-8) | `test_braking[hand-written numpy + solve_ivp]` | 61.053 ms | 27.23 |
| paper A braking to the stop (standard, rtol 1e-8) | `test_braking[brakelab scipy path]` | 79.523 ms | 35.47 |
| paper A panel solve (both brakes) | `test_panel_solve[brakelab]` | 2.805 ms | 1.00 |
| paper A panel solve (both brakes) | `test_panel_solve[brakelab scipy path]` | 63.774 ms | 22.74 |
| paper A rhs | `test_car_rhs[hand-written numpy]` | 2.05 us | 0.80 |
| paper A rhs | `test_car_rhs[brakelab]` | 2.57 us | 1.00 |
| paper A rhs | `test_car_rhs[pydy cython]` | 7.91 us | 3.08 |
| paper A rhs | `test_car_rhs[pydy lambdify]` | 13.12 us | 5.10 |
| paper A solve | `test_car_solve_brakelab_simulate` | 3.275 ms | 0.08 |
| paper A solve | `test_car_solve_pydy_integrate[cython]` | 34.925 ms | 0.81 |
| paper A solve | `test_car_solve[hand-written numpy]` | 41.966 ms | 0.97 |
| paper A solve | `test_car_solve[brakelab]` | 43.168 ms | 1.00 |
| paper A solve | `test_car_solve_pydy_integrate[lambdify]` | 57.270 ms | 1.33 |
| paper A solve | `test_car_solve[pydy cython]` | 110.368 ms | 2.56 |
| paper A solve | `test_car_solve[pydy lambdify]` | 148.924 ms | 3.45 |
| start-up | `test_startup_imports` | 789.210 ms | 0.94 |
| start-up | `test_startup_brakelab` | 840.312 ms | 1.00 |

Baseline taken with `benchmarks/run.py --save-baseline` on 2 CPUs (Python 3.11.7), load average 0.43 before and 0.52 after (the machine is shared: the ratios to a peer in the same run are what to compare).
