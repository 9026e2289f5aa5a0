# libslipscale: host orchestration (src/) over the device-callable kernels (kernels/).
# Tpetra/Belos/MueLu headers are confined to assembly/fe_system, solvers/ and problems/.
add_library(slipscale_kernels INTERFACE)
target_include_directories(slipscale_kernels INTERFACE ${PROJECT_SOURCE_DIR}/kernels)
target_link_libraries(slipscale_kernels INTERFACE slipscale::trilinos)

# The git commit the program is built from (summary.json, --version), refreshed every build.
set(SLIPSCALE_VERSION_CPP ${CMAKE_CURRENT_BINARY_DIR}/version.cpp)
add_custom_target(slipscale_version
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUT=${SLIPSCALE_VERSION_CPP}
          -DVERSION=${PROJECT_VERSION} -P ${PROJECT_SOURCE_DIR}/cmake/SlipscaleVersion.cmake
  BYPRODUCTS ${SLIPSCALE_VERSION_CPP}
  COMMENT "slipscale: git version")

add_library(slipscale
  ${SLIPSCALE_VERSION_CPP}
  io/command_line.cpp
  geometry/knot_vector.cpp
  geometry/fourier_profile.cpp
  geometry/patch.cpp
  geometry/sample.cpp
  assembly/discretization.cpp
  assembly/body_quadrature.cpp
  assembly/fe_graph.cpp
  assembly/element_colours.cpp
  assembly/fe_system.cpp
  assembly/fe_system_fields.cpp
  assembly/face_loads.cpp
  assembly/mechanics_problem.cpp
  solvers/linear_solver.cpp
  solvers/direct_solver.cpp
  solvers/newton.cpp
  io/scene.cpp
  io/scene_keys.cpp
  io/scene_schema.cpp
  io/scene_validator.cpp
  io/resolved_scene.cpp
  io/output_dir.cpp
  io/step_writers.cpp
  io/summary.cpp
  io/results_table.cpp
  io/run_files.cpp
  io/h5_file.cpp
  io/checkpoint.cpp
  io/checkpoint_records.cpp
  io/field_file.cpp
  problems/compression.cpp
  problems/sliding.cpp
  problems/sliding_checkpoint.cpp
  problems/sliding_time_line.cpp
  problems/field_frames.cpp
  stepping/time_line.cpp
  stepping/predictor.cpp
  contact/enforcement.cpp
  homogenization/averages.cpp
  homogenization/measures.cpp
  homogenization/steady_state.cpp
  contact/surface_curve.cpp
  contact/mortar_segments.cpp
  contact/weighted_gap.cpp
  contact/mortar_contact.cpp
  thermal/thermal_system.cpp
  thermal/nitsche_contact.cpp
  thermal/thermal_phase.cpp
  util/timers.cpp
  util/profile.cpp
  util/stop_signal.cpp
  util/blas_threads.cpp
  runner/run_scene.cpp
  study/study.cpp
  study/study_table.cpp
  study/sweep.cpp
)
add_dependencies(slipscale slipscale_version)
target_include_directories(slipscale PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(slipscale PUBLIC slipscale_kernels slipscale::trilinos slipscale::deps
                                        ${CMAKE_DL_LIBS})
target_compile_options(slipscale PRIVATE -Wall -Wextra)
