# Test harness: slipscale_add_test(NAME <n> SOURCES <s...> [NP <1;2>] [LABELS <l...>])
# builds one GoogleTest executable and registers it once per rank count, through
# CMake's MPIEXEC_* variables, as <name>_np<N>.
find_package(GTest REQUIRED)
include(GoogleTest)

set(SLIPSCALE_MPIEXEC_EXTRA --allow-run-as-root --oversubscribe CACHE STRING
    "Extra mpiexec flags (everything runs as root on the project machines)")

function(slipscale_add_test)
  cmake_parse_arguments(T "" "NAME" "SOURCES;NP;LABELS" ${ARGN})
  if(NOT T_NP)
    set(T_NP 1)
  endif()
  add_executable(${T_NAME} ${T_SOURCES} ${PROJECT_SOURCE_DIR}/tests/test_main.cpp)
  target_link_libraries(${T_NAME} PRIVATE slipscale GTest::gtest)
  foreach(np ${T_NP})
    set(labels ${T_LABELS})
    if(np GREATER 1)
      list(APPEND labels mpi)
    endif()
    add_test(NAME ${T_NAME}_np${np}
             COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} ${np} ${SLIPSCALE_MPIEXEC_EXTRA}
                     ${MPIEXEC_PREFLAGS} $<TARGET_FILE:${T_NAME}> ${MPIEXEC_POSTFLAGS}
             WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
    set_tests_properties(${T_NAME}_np${np} PROPERTIES LABELS "${labels}" PROCESSORS ${np}
                         ENVIRONMENT "OMP_PROC_BIND=false;SLIPSCALE_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
  endforeach()
endfunction()
