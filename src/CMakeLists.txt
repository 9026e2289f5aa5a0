# libslipscale: host orchestration (src/) over the device-callable kernels (kernels/).
# Tpetra/Belos/MueLu headers are confined to assembly/fe_system, solvers/ and problems/.
add_library(slipscale_kernels INTERFACE)
target_include_directories(slipscale_kernels INTERFACE ${PROJECT_SOURCE_DIR}/kernels)
target_link_libraries(slipscale_kernels INTERFACE slipscale::trilinos)

add_library(slipscale
  geometry/knot_vector.cpp
  geometry/fourier_profile.cpp
  geometry/patch.cpp
  geometry/sample.cpp
  assembly/discretization.cpp
  assembly/body_quadrature.cpp
  assembly/fe_graph.cpp
  assembly/fe_system.cpp
  assembly/face_loads.cpp
  assembly/mechanics_problem.cpp
  solvers/linear_solver.cpp
  solvers/newton.cpp
  io/scene.cpp
  problems/compression.cpp
  problems/sliding.cpp
  contact/surface_curve.cpp
  contact/mortar_segments.cpp
  contact/weighted_gap.cpp
  contact/mortar_contact.cpp
  thermal/thermal_system.cpp
  thermal/thermal_phase.cpp
)
target_include_directories(slipscale PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(slipscale PUBLIC slipscale_kernels slipscale::trilinos slipscale::deps)
target_compile_options(slipscale PRIVATE -Wall -Wextra)
