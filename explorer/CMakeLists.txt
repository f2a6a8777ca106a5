# The program pfmd-explorer: command line, files and the user (design.md §2).

# Code the commands and tests share: units on the command line, output files, trace files, cases/.
add_library(pfmd_explorer_core STATIC
  cli.c
  units.c
  outfile.c
  trace_csv.c
  trace_read.c
  cases.c
  scenario.c
  speed_search.c
  store.c
  progress.c
  sweep_plan.c
  sweep_output.c
  sweep.c
  charts.c
  published.c
  report.c
  fit_forward.c)
target_include_directories(pfmd_explorer_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(pfmd_explorer_core PUBLIC pfmd_physics pfmd_vision PRIVATE pfmd_udunits PkgConfig::YAML SQLite::SQLite3
                      OpenMP::OpenMP_C cjson)
# The cases/ folder of the source tree is the default; PFMD_CASES or --cases choose another.
target_compile_definitions(pfmd_explorer_core PRIVATE PFMD_CASES_DIR="${PROJECT_SOURCE_DIR}/cases")

add_executable(pfmd-explorer
  main.c
  cmd_simulate.c
  cmd_convert.c
  cmd_limits.c
  cmd_sweep.c
  cmd_chart.c
  cmd_init.c
  cmd_mass.c
  cmd_fit.c
  cmd_synth.c)
# Debian's cJSON config defines the imported target `cjson` (headers as <cjson/cJSON.h>).
target_link_libraries(pfmd-explorer PRIVATE pfmd_explorer_core pfmd_fit pfmd_physics pfmd_udunits cjson SQLite::SQLite3
                      ${MATH_LIBRARY})
target_compile_definitions(pfmd-explorer PRIVATE PFMD_VERSION="${PROJECT_VERSION}")
# The binary lands at build/pfmd-explorer, where README and tests expect it.
set_target_properties(pfmd-explorer PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
