add_executable(slipscale_exe slipscale.cpp)
set_target_properties(slipscale_exe PROPERTIES OUTPUT_NAME slipscale)
target_link_libraries(slipscale_exe PRIVATE slipscale)
# The interpreter that has matplotlib (Debian's /usr/bin/python3, not a pyenv shim).
find_program(SLIPSCALE_PLOT_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(SLIPSCALE_PLOT_PYTHON)
  execute_process(COMMAND ${SLIPSCALE_PLOT_PYTHON} -c "import matplotlib, numpy"
                  RESULT_VARIABLE _mpl OUTPUT_QUIET ERROR_QUIET)
  if(_mpl EQUAL 0)
    set_property(SOURCE ${PROJECT_SOURCE_DIR}/src/io/run_files.cpp TARGET_DIRECTORY slipscale
      APPEND PROPERTY COMPILE_DEFINITIONS
      SLIPSCALE_PYTHON="${SLIPSCALE_PLOT_PYTHON}" SLIPSCALE_PLOT_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
  endif()
endif()
