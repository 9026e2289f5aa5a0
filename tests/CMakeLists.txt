slipscale_add_test(NAME test_assembly SOURCES assembly/test_assembly.cpp NP 1 2 LABELS unit)
slipscale_add_test(NAME test_linear_solver SOURCES solvers/test_linear_solver.cpp NP 1 2 LABELS unit)
slipscale_add_test(NAME test_newton SOURCES solvers/test_newton.cpp NP 1 2 LABELS unit)
slipscale_add_test(NAME test_newton_reversal SOURCES solvers/test_newton_reversal.cpp NP 1 2 LABELS unit)
slipscale_add_test(NAME test_newton_watchdog SOURCES solvers/test_newton_watchdog.cpp NP 1 2 LABELS unit)
slipscale_add_test(NAME test_bspline SOURCES basis/test_bspline.cpp LABELS unit)
slipscale_add_test(NAME test_geometry SOURCES geometry/test_geometry.cpp LABELS unit)
slipscale_add_test(NAME test_elastic_ogden SOURCES material/test_elastic_ogden.cpp LABELS unit)
slipscale_add_test(NAME test_element_tangent SOURCES assembly/test_element_tangent.cpp LABELS unit)
slipscale_add_test(NAME test_patch_test SOURCES problems/test_patch_test.cpp NP 1 2 LABELS unit)
slipscale_add_test(NAME test_manufactured SOURCES problems/test_manufactured.cpp LABELS unit)
slipscale_add_test(NAME test_compression SOURCES problems/test_compression.cpp NP 1 2 LABELS unit)
slipscale_add_test(NAME test_scene SOURCES io/test_scene.cpp LABELS unit)
slipscale_add_test(NAME test_stepping SOURCES stepping/test_stepping.cpp NP 1 2 LABELS unit)

# Regression: the driver's SUMMARY line against stored values (rtol 1e-8, atol 1e-12 per value;
# regenerate deliberately: python3 tests/regression/check_summary.py --regenerate REF -- CMD).
#   slipscale_add_regression(NAME SCENE NP ranks...)
function(slipscale_add_regression name scene)
  foreach(np ${ARGN})
    add_test(NAME regression_${name}_np${np}
             COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/regression/check_summary.py
                     ${CMAKE_CURRENT_SOURCE_DIR}/regression/${name}.json --
                     ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} ${np} ${SLIPSCALE_MPIEXEC_EXTRA}
                     $<TARGET_FILE:slipscale_exe> run ${scene}
                     --force --out ${CMAKE_CURRENT_BINARY_DIR}/regression_${name}_np${np})
    set(labels regression)
    if(np GREATER 1)
      list(APPEND labels mpi)
    endif()
    set_tests_properties(regression_${name}_np${np} PROPERTIES LABELS "${labels}" PROCESSORS ${np}
                         ENVIRONMENT "OMP_PROC_BIND=false")
  endforeach()
endfunction()
# A Python script test run on NP ranks, for each NP given:
#   PYTHON SCRIPT SLIPSCALE MPIEXEC NP WORKDIR [MPIEXEC_EXTRA ...]   (labels unit, and mpi for NP > 1)
function(slipscale_add_mpi_script_test name python script)
  foreach(np ${ARGN})
    add_test(NAME ${name}_np${np}
             COMMAND ${python} ${CMAKE_CURRENT_SOURCE_DIR}/${script}
                     $<TARGET_FILE:slipscale_exe> ${MPIEXEC_EXECUTABLE} ${np}
                     ${CMAKE_CURRENT_BINARY_DIR}/${name}_np${np} ${SLIPSCALE_MPIEXEC_EXTRA})
    set(labels unit)
    if(np GREATER 1)
      list(APPEND labels mpi)
    endif()
    set_tests_properties(${name}_np${np} PROPERTIES LABELS "${labels}" PROCESSORS ${np}
      ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMP_PROC_BIND=false")
  endforeach()
endfunction()
if(Python3_Interpreter_FOUND)
  # The command line: bad calls end in one line with exit 1 (2 for usage) and no result files.
  add_test(NAME test_cli
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_cli.py
                   $<TARGET_FILE:slipscale_exe> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/cli)
  set_tests_properties(test_cli PROPERTIES LABELS unit ENVIRONMENT
    "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMP_PROC_BIND=false")
  # slipscale sweep end to end: failure isolation, table = single runs, kill and resume, bad
  # studies (tests/study/test_sweep.py).
  slipscale_add_mpi_script_test(test_sweep ${Python3_EXECUTABLE} study/test_sweep.py 1 2)
  # Checkpoint and restart: stop/SIGTERM/kill -9 and restart equal the uninterrupted run, bad
  # checkpoints refused (tests/io/test_restart.py; h5py, hence the Python with numpy).
  if(SLIPSCALE_PLOT_PYTHON)
    slipscale_add_mpi_script_test(test_restart ${SLIPSCALE_PLOT_PYTHON} io/test_restart.py 1 2)
  endif()
  # The field output as a user opens it: h5py checks and a ParaView rendering (label client;
  # tests/io/test_fields_client.py). Needs pvpython and xvfb-run (cmake/install-debian-deps.sh).
  find_program(SLIPSCALE_PVPYTHON pvpython)
  find_program(SLIPSCALE_XVFB_RUN xvfb-run)
  if(SLIPSCALE_PLOT_PYTHON AND SLIPSCALE_PVPYTHON AND SLIPSCALE_XVFB_RUN)
    add_test(NAME test_fields_client
             COMMAND ${SLIPSCALE_PLOT_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/io/test_fields_client.py
                     $<TARGET_FILE:slipscale_exe> ${SLIPSCALE_PVPYTHON} ${SLIPSCALE_XVFB_RUN}
                     ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/fields_client)
    set_tests_properties(test_fields_client PROPERTIES LABELS client RUN_SERIAL TRUE
      ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMP_PROC_BIND=false")
  else()
    message(WARNING "slipscale: pvpython or xvfb-run not found: test_fields_client not registered "
                    "(apt-get install paraview python3-paraview xvfb)")
  endif()
  # The self-consistent temperature jump (tests/thermal/test_self_consistent.py).
  add_test(NAME test_self_consistent
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/thermal/test_self_consistent.py
                   $<TARGET_FILE:slipscale_exe> ${CMAKE_CURRENT_BINARY_DIR}/self_consistent)
  set_tests_properties(test_self_consistent PROPERTIES LABELS unit
    ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMP_PROC_BIND=false")
  slipscale_add_regression(compression ${PROJECT_SOURCE_DIR}/drivers/scenes/compression.yaml 1 2)
  slipscale_add_regression(coarse-default ${CMAKE_CURRENT_SOURCE_DIR}/regression/coarse-default.yaml 1 2)
  # The bilateral scene halves its step, and its damped Newton iterations can turn a round-off
  # difference into a different path: the OpenMP Trilinos build (other library round-off)
  # ended 1e-4 away from the Serial reference (25 halvings). There the check is instead that
  # one and two threads take the same path: the regression tolerance, 1e-8 (measured 1.1e-12,
  # thread-dependent norms moving a converged iterate within Newton's tolerance; with the
  # atomic scatter of before, 1.2e-4: another path). README, Verification.
  if(SLIPSCALE_KOKKOS_OPENMP)
    set(_scene ${CMAKE_CURRENT_SOURCE_DIR}/regression/coarse-bilateral.yaml)
    add_test(NAME regression_coarse-bilateral_threads
             COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/regression/check_threads.py
                     1e-8 -- $<TARGET_FILE:slipscale_exe> run ${_scene} --force
                     --out ${CMAKE_CURRENT_BINARY_DIR}/regression_coarse-bilateral_threads)
    set_tests_properties(regression_coarse-bilateral_threads PROPERTIES LABELS regression
                         PROCESSORS 2)
  else()
    slipscale_add_regression(coarse-bilateral ${CMAKE_CURRENT_SOURCE_DIR}/regression/coarse-bilateral.yaml 1)
  endif()
endif()
slipscale_add_test(NAME test_thermo_viscoelastic SOURCES material/test_thermo_viscoelastic.cpp LABELS unit)
slipscale_add_test(NAME test_state SOURCES assembly/test_state.cpp NP 1 2 LABELS unit)
slipscale_add_test(NAME test_contact_geometry SOURCES contact/test_contact_geometry.cpp LABELS unit)
slipscale_add_test(NAME test_mortar_gap SOURCES contact/test_mortar_gap.cpp LABELS unit)
slipscale_add_test(NAME test_contact_patch SOURCES contact/test_contact_patch.cpp NP 1 2 LABELS unit)
slipscale_add_test(NAME test_contact_tangent SOURCES contact/test_contact_tangent.cpp LABELS unit)
slipscale_add_test(NAME test_thermal_patch SOURCES thermal/test_thermal_patch.cpp NP 1 2 LABELS unit)
slipscale_add_test(NAME test_thermal_phase SOURCES thermal/test_thermal_phase.cpp LABELS unit)
slipscale_add_test(NAME test_constriction SOURCES thermal/test_constriction.cpp LABELS verification)
slipscale_add_test(NAME test_sliding SOURCES problems/test_sliding.cpp LABELS unit)
slipscale_add_test(NAME test_steady_stop SOURCES problems/test_steady_stop.cpp LABELS verification)
slipscale_add_test(NAME test_sliding_flat SOURCES problems/test_sliding_flat.cpp NP 1 2 LABELS unit)
slipscale_add_test(NAME test_westergaard SOURCES contact/test_westergaard.cpp LABELS verification)
slipscale_add_test(NAME test_sliding_periodic SOURCES problems/test_sliding_periodic.cpp LABELS verification)
slipscale_add_test(NAME test_rate SOURCES problems/test_rate.cpp LABELS verification)
