slipscale_add_test(NAME test_assembly SOURCES assembly/test_assembly.cpp NP 1 2 LABELS unit)
slipscale_add_test(NAME test_linear_solver SOURCES solvers/test_linear_solver.cpp NP 1 2 LABELS unit)
