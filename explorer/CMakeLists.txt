# The program pfmd-explorer: command line, files and the user (design.md §2).
#
# Each folder is a layer and its own shared library, linked with --no-undefined to the layers below it
# only, so the linker refuses a call from a lower layer into a higher one (tests/check_layers.py checks
# the includes the same way):
#
#   cli, io  →  store  →  study  →  report  →  sweep  →  commands  →  main.c
#
# cli/ and io/ do not use each other. Every layer may use base/, physics/, vision/ and fit/ as its
# README says.

function(pfmd_layer name)
  add_library(${name} SHARED ${ARGN})
  target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_options(${name} PRIVATE LINKER:--no-undefined)
  set_target_properties(${name} PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)
endfunction()

# argv text → SI values (UDUNITS-2), usage errors, the progress line
pfmd_layer(pfmd_cli cli/units.c cli/cli.c cli/progress.c)
target_link_libraries(pfmd_cli PUBLIC pfmd_base PRIVATE pfmd_udunits ${MATH_LIBRARY})

# atomic output files, JSON values, trace files (reading and writing), YAML through libyaml's emitter, URDF
# robot descriptions through libxml2
pfmd_layer(pfmd_io io/outfile.c io/json.c io/trace_csv.c io/trace_read.c io/yaml_out.c io/urdf.c)
# Debian's cJSON config defines the imported target `cjson` (headers as <cjson/cJSON.h>).
target_link_libraries(pfmd_io PUBLIC pfmd_base pfmd_physics cjson PRIVATE PkgConfig::YAML LibXml2::LibXml2 ${MATH_LIBRARY})

# the SQLite results store: schema, transactions, rows, exports
pfmd_layer(pfmd_store store/method.c store/hash.c store/store_sql.c store/store_schema.c store/store_open.c
  store/store_rows.c store/store_plan.c store/store_keys.c store/store_export.c store/store_lock.c
  store/store_import.c)
target_link_libraries(pfmd_store PUBLIC pfmd_io PkgConfig::NETTLE PRIVATE SQLite::SQLite3 ${MATH_LIBRARY})

# cases/ files and studies (study/README.md), scenarios, the plan of a sweep, the fit's forward model, the
# output folder
pfmd_layer(pfmd_study
  study/yaml_doc.c
  study/case_file.c
  study/cases_body.c
  study/cases_device.c
  study/cases_robot.c
  study/robot_payload.c
  study/study.c
  study/study_published.c
  study/study_expand.c
  study/cases.c
  study/scenario.c
  study/sweep_plan.c
  study/fit_forward.c
  study/layout.c
  study/mechanism_table.c
  study/uncertainty.c
  study/model_params.c
  study/study_vary.c
  study/study_uncertainty.c)
target_link_libraries(pfmd_study PUBLIC pfmd_store pfmd_physics pfmd_cli PRIVATE PkgConfig::YAML GSL::gsl ${MATH_LIBRARY})
# The cases/ folder of the source tree is the default; PFMD_CASES or --cases choose another.
target_compile_definitions(pfmd_study PRIVATE PFMD_CASES_DIR="${PROJECT_SOURCE_DIR}/cases")

# charts of a sweep, report.html, exports and summary.json, the comparison with published figures
pfmd_layer(pfmd_report report/charts.c report/charts_force.c report/charts_errors.c report/charts_formula.c report/report.c report/published.c report/summary.c report/mechanisms.c
  report/uncertainty_report.c report/sobol_report.c report/charts_sobol.c report/pcons_map.c
  report/study_tables.c)
target_link_libraries(pfmd_report PUBLIC pfmd_study pfmd_vision PRIVATE OpenMP::OpenMP_C ${MATH_LIBRARY})

# the sweep engine: grid of impacts on all cores, speed search, companions, and the ranks of an MPI job
# (Open MPI: only this layer links MPI; commands/ reaches it through sweep_mpi.h)
pfmd_layer(pfmd_sweep sweep/sweep.c sweep/speed_search.c sweep/sweep_mpi.c sweep/sweep_mpi_rank0.c
  sweep/sweep_mpi_worker.c)
target_link_libraries(pfmd_sweep PUBLIC pfmd_report pfmd_cli PRIVATE OpenMP::OpenMP_C MPI::MPI_C ${MATH_LIBRARY})

# one file per command (cmd_*.c), the model options simulate, synth and fit share, the parts of fit
# (commands/README.md)
pfmd_layer(pfmd_commands
  commands/cmd_chart.c
  commands/cmd_convert.c
  commands/convert_checks.c
  commands/cmd_fit.c
  commands/cmd_init.c
  commands/cmd_limits.c
  commands/cmd_mass.c
  commands/cmd_sensitivity.c
  commands/cmd_simulate.c
  commands/cmd_sweep.c
  commands/cmd_merge.c

  commands/cmd_synth.c
  commands/model_options.c
  commands/fit_build.c
  commands/fit_report.c
  commands/fit_material.c
  commands/fit_precontact.c
  commands/fit_gate.c
  commands/fit_chart.c)
target_link_libraries(pfmd_commands PUBLIC pfmd_sweep pfmd_fit PRIVATE ${MATH_LIBRARY})

add_executable(pfmd-explorer main.c)
target_link_libraries(pfmd-explorer PRIVATE pfmd_commands)
# The binary lands at build/pfmd-explorer, where README and tests expect it.
set_target_properties(pfmd-explorer PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
