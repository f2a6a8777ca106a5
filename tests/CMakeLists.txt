# Tests run by CTest, and benchmark programs (built, not run by CTest: they print figures).

# Benchmarks: build/tests/bench_*
add_executable(bench_impacts bench/bench_impacts.c)
target_link_libraries(bench_impacts PRIVATE pfmd_test_reference pfmd_physics ${MATH_LIBRARY})
add_executable(bench_sweep bench/bench_sweep.c)
target_link_libraries(bench_sweep PRIVATE pfmd_commands)
add_executable(bench_store bench/bench_store.c)
target_link_libraries(bench_store PRIVATE pfmd_store)
add_executable(bench_fit bench/bench_fit.c)
target_link_libraries(bench_fit PRIVATE pfmd_fit pfmd_commands pfmd_physics ${MATH_LIBRARY})

# layers: no include cycle between units, no include from a lower layer into a higher one (and the checker
# catches both in a tree made to break them)
add_test(NAME check_layers COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.py ${PROJECT_SOURCE_DIR})
add_test(NAME check_layers_self_test COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.py --self-test)

add_executable(test_conversion test_conversion.c)
target_include_directories(test_conversion PRIVATE ${CMOCKA_INCLUDE_DIR})
target_link_libraries(test_conversion PRIVATE pfmd_physics ${CMOCKA_LIBRARIES})
add_test(NAME conversion COMMAND test_conversion)

# explorer: units parsing (cmocka) and the simulate command line (bash)
add_executable(test_units test_units.c)
target_include_directories(test_units PRIVATE ${CMOCKA_INCLUDE_DIR})
target_link_libraries(test_units PRIVATE pfmd_commands ${CMOCKA_LIBRARIES})
add_test(NAME units COMMAND test_units)
add_test(NAME cli_bad_input COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_bad_input.sh $<TARGET_FILE:pfmd-explorer>)

# physics: closed forms, the independent RK4 reference, energy, friction, device, trace analysis
add_library(pfmd_test_reference STATIC reference/rk4.c reference/peers.c reference/matrix.c reference/accuracy.c reference/models.c)
target_link_libraries(pfmd_test_reference PUBLIC pfmd_physics ${MATH_LIBRARY})
add_executable(test_physics test_physics.c)
target_include_directories(test_physics PRIVATE ${CMOCKA_INCLUDE_DIR})
target_link_libraries(test_physics PRIVATE pfmd_test_reference pfmd_physics ${CMOCKA_LIBRARIES} ${MATH_LIBRARY})
add_test(NAME physics COMMAND test_physics)
# issue 16's mechanisms: progressive and tabulated pads, a structured PFMD, the cobot's stop drive
add_executable(test_stop_phase test_stop_phase.c)
target_include_directories(test_stop_phase PRIVATE ${CMOCKA_INCLUDE_DIR})
target_link_libraries(test_stop_phase PRIVATE pfmd_physics ${CMOCKA_LIBRARIES} ${MATH_LIBRARY})
add_test(NAME stop_phase COMMAND test_stop_phase)

add_executable(test_mechanisms test_mechanisms.c)
target_include_directories(test_mechanisms PRIVATE ${CMOCKA_INCLUDE_DIR})
target_link_libraries(test_mechanisms PRIVATE pfmd_test_reference pfmd_physics ${CMOCKA_LIBRARIES} ${MATH_LIBRARY})
add_test(NAME mechanisms COMMAND test_mechanisms)
set_tests_properties(physics PROPERTIES TIMEOUT 300)

# explorer: reading force traces as PFMD software exports them
add_executable(test_trace_read test_trace_read.c)
target_include_directories(test_trace_read PRIVATE ${CMOCKA_INCLUDE_DIR})
target_link_libraries(test_trace_read PRIVATE pfmd_commands ${CMOCKA_LIBRARIES})
target_compile_definitions(test_trace_read PRIVATE PFMD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_test(NAME trace_read COMMAND test_trace_read)

# explorer: convert, limits and simulate with cases/, end to end (bash)
add_test(NAME cli_convert COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_convert.sh $<TARGET_FILE:pfmd-explorer>
         ${PROJECT_SOURCE_DIR})

# explorer: cases/ data and its loader
add_executable(test_cases test_cases.c)
target_include_directories(test_cases PRIVATE ${CMOCKA_INCLUDE_DIR})
target_link_libraries(test_cases PRIVATE pfmd_commands ${CMOCKA_LIBRARIES} ${MATH_LIBRARY})
target_compile_definitions(test_cases PRIVATE PFMD_CASES_DIR="${PROJECT_SOURCE_DIR}/cases")
add_test(NAME cases COMMAND test_cases)

# explorer: distributions, Latin hypercube samples, percentiles, Sobol' indices (closed forms)
add_executable(test_uncertainty test_uncertainty.c)
target_include_directories(test_uncertainty PRIVATE ${CMOCKA_INCLUDE_DIR})
target_link_libraries(test_uncertainty PRIVATE pfmd_study ${CMOCKA_LIBRARIES} ${MATH_LIBRARY})
add_test(NAME uncertainty COMMAND test_uncertainty)
# report: an uncertainty study's P(conservative) map against a hand count on a plan built by hand
add_executable(test_pcons_map test_pcons_map.c)
target_include_directories(test_pcons_map PRIVATE ${CMOCKA_INCLUDE_DIR})
target_link_libraries(test_pcons_map PRIVATE pfmd_report ${CMOCKA_LIBRARIES} ${MATH_LIBRARY})
add_test(NAME pcons_map COMMAND test_pcons_map)

# explorer: permissible-speed root finding
add_executable(test_speed_search test_speed_search.c)
target_include_directories(test_speed_search PRIVATE ${CMOCKA_INCLUDE_DIR})
target_link_libraries(test_speed_search PRIVATE pfmd_commands ${CMOCKA_LIBRARIES} ${MATH_LIBRARY})
add_test(NAME speed_search COMMAND test_speed_search)
# the permissible speed of a model linear in v from one point (physics/linearity.h), against root finding
add_executable(test_linear_speed test_linear_speed.c)
target_include_directories(test_linear_speed PRIVATE ${CMOCKA_INCLUDE_DIR})
target_link_libraries(test_linear_speed PRIVATE pfmd_test_reference pfmd_commands ${CMOCKA_LIBRARIES} ${MATH_LIBRARY})
add_test(NAME linear_speed COMMAND test_linear_speed)

# explorer: the sweep end to end — counts, determinism, kill -9 and Ctrl-C resume, malformed studies
# charts and report: PNG and valid SVG of every chart, what they say, --chart-format, report.html in headless
# Chromium (tests/browser_report.py)
add_test(NAME cli_charts COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_charts.sh $<TARGET_FILE:pfmd-explorer> ${PROJECT_SOURCE_DIR})
set_tests_properties(cli_charts PROPERTIES TIMEOUT 900)
add_test(NAME cli_payload COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_payload.sh $<TARGET_FILE:pfmd-explorer> ${PROJECT_SOURCE_DIR}/cases)
add_test(NAME cli_vary COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_vary.sh $<TARGET_FILE:pfmd-explorer> ${PROJECT_SOURCE_DIR}/cases)
add_test(NAME cli_linear_speed COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_linear_speed.sh $<TARGET_FILE:pfmd-explorer> ${PROJECT_SOURCE_DIR}/cases)
add_test(NAME cli_uncertainty COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_uncertainty.sh $<TARGET_FILE:pfmd-explorer> ${PROJECT_SOURCE_DIR}/cases)
add_test(NAME cli_sweep COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_sweep.sh $<TARGET_FILE:pfmd-explorer>)
set_tests_properties(cli_sweep PROPERTIES TIMEOUT 600)

# explorer: the results store — schema/version, resume, transactions, kill -9, reset, read-only, exports, summary
add_executable(test_published test_published.c)
target_include_directories(test_published PRIVATE ${CMOCKA_INCLUDE_DIR})
target_link_libraries(test_published PRIVATE pfmd_commands ${CMOCKA_LIBRARIES} ${MATH_LIBRARY})
target_compile_definitions(test_published PRIVATE PFMD_CASES_DIR="${PROJECT_SOURCE_DIR}/cases")
add_test(NAME published COMMAND test_published)
add_executable(test_store test_store.c store_fixture.c)
target_include_directories(test_store PRIVATE ${CMOCKA_INCLUDE_DIR})
target_link_libraries(test_store PRIVATE pfmd_commands SQLite::SQLite3 ${CMOCKA_LIBRARIES} ${MATH_LIBRARY})
add_test(NAME store COMMAND test_store)
add_executable(test_store_export test_store_export.c store_fixture.c)
target_include_directories(test_store_export PRIVATE ${CMOCKA_INCLUDE_DIR})
target_link_libraries(test_store_export PRIVATE pfmd_commands ${CMOCKA_LIBRARIES} ${MATH_LIBRARY})
add_test(NAME store_export COMMAND test_store_export)

# fit: identification with Ceres (recovery, coverage, joint fits, compression, identifiability) and its CLI
add_executable(test_fit test_fit.c)
target_include_directories(test_fit PRIVATE ${CMOCKA_INCLUDE_DIR})
target_link_libraries(test_fit PRIVATE pfmd_fit pfmd_commands pfmd_physics ${CMOCKA_LIBRARIES} ${MATH_LIBRARY})
add_test(NAME fit COMMAND test_fit)
set_tests_properties(fit PROPERTIES TIMEOUT 300)
add_test(NAME cli_fit COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_fit.sh $<TARGET_FILE:pfmd-explorer> ${PROJECT_SOURCE_DIR})
set_tests_properties(cli_fit PROPERTIES TIMEOUT 300)

# physics + explorer: the robot's apparent mass (Khatib, Bullet multibody) and its robot data
add_executable(test_robot_mass test_robot_mass.c)
target_include_directories(test_robot_mass PRIVATE ${CMOCKA_INCLUDE_DIR})
target_link_libraries(test_robot_mass PRIVATE pfmd_commands pfmd_physics ${CMOCKA_LIBRARIES} ${MATH_LIBRARY})
target_compile_definitions(test_robot_mass PRIVATE PFMD_CASES_DIR="${PROJECT_SOURCE_DIR}/cases")
add_test(NAME robot_mass COMMAND test_robot_mass)

# hardening: file-system faults (unwritable folder, full disk, read-only and corrupt stores) and the
# bad-input matrix of every command
add_test(NAME cli_faults COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_faults.sh $<TARGET_FILE:pfmd-explorer>)
set_tests_properties(cli_faults PROPERTIES TIMEOUT 300)
add_test(NAME cli_matrix COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_matrix.sh $<TARGET_FILE:pfmd-explorer>)
set_tests_properties(cli_matrix PROPERTIES TIMEOUT 300)
# the seed's published results as the default cases reproduce them (issue 9, cases/calibration/README.md)
add_test(NAME cli_seed COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_seed.sh $<TARGET_FILE:pfmd-explorer> ${PROJECT_SOURCE_DIR}/cases)
set_tests_properties(cli_seed PROPERTIES TIMEOUT 900)
# the mechanism table (issue 16) in report.html and summary.json: current, and stale when a case file changes
add_test(NAME cli_mechanisms COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_mechanisms.sh $<TARGET_FILE:pfmd-explorer> ${PROJECT_SOURCE_DIR}/cases)
set_tests_properties(cli_mechanisms PROPERTIES TIMEOUT 600)
# valgrind memcheck of a small study (valgrind cannot run AddressSanitizer binaries)
if(NOT PFMD_SANITIZE)
  add_test(NAME valgrind_sweep COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/valgrind_sweep.sh $<TARGET_FILE:pfmd-explorer>)
  set_tests_properties(valgrind_sweep PROPERTIES TIMEOUT 300)
endif()
# libFuzzer harnesses: only with -DPFMD_FUZZ=ON and CC=clang (tests/fuzz/CMakeLists.txt)
add_subdirectory(fuzz)

# vision: ticks and scaling, contours on analytic fields, pixels where their data say, bad data (cmocka);
# vis_demo OUTDIR writes sample charts to look at (the file writing lives in the demo, not in vision/)
add_executable(test_vision vision/test_vision.c)
target_include_directories(test_vision PRIVATE ${CMOCKA_INCLUDE_DIR})
target_link_libraries(test_vision PRIVATE pfmd_vision ${CMOCKA_LIBRARIES} ${MATH_LIBRARY})
add_test(NAME vision COMMAND test_vision)
# vision's PNG encoder: a chart's PNG decodes to its raw pixels, RGBA round trips, bad arguments
add_executable(test_png vision/test_png.c)
target_include_directories(test_png PRIVATE ${CMOCKA_INCLUDE_DIR})
target_link_libraries(test_png PRIVATE pfmd_vision PNG::PNG ${CMOCKA_LIBRARIES})
add_test(NAME vision_png COMMAND test_png)
# vision_labels: label placement on the display list, colours by meaning, text sizes; vision_svg: the SVG backend
foreach(part labels svg)
  add_executable(test_vision_${part} vision/test_vision_${part}.c)
  target_include_directories(test_vision_${part} PRIVATE ${CMOCKA_INCLUDE_DIR})
  target_link_libraries(test_vision_${part} PRIVATE pfmd_vision ${CMOCKA_LIBRARIES} ${MATH_LIBRARY})
  add_test(NAME vision_${part} COMMAND test_vision_${part})
endforeach()
add_executable(vis_demo vision/vis_demo.c)
target_link_libraries(vis_demo PRIVATE pfmd_vision ${MATH_LIBRARY})
add_test(NAME vision_demo COMMAND vis_demo ${CMAKE_CURRENT_BINARY_DIR}/vision_demo)

# issue 14, the sweep you can trust: SIGINT/SIGTERM stop every phase within a second and are recorded,
# leftover temporary files, the scenario limit, YAML depth, duplicate free masses, unique chart names,
# progress on a non-terminal, the charts counted per study
add_executable(test_trust_sweep test_trust_sweep.c)
target_include_directories(test_trust_sweep PRIVATE ${CMOCKA_INCLUDE_DIR})
target_link_libraries(test_trust_sweep PRIVATE pfmd_commands ${CMOCKA_LIBRARIES})
add_test(NAME trust_sweep COMMAND test_trust_sweep)
add_test(NAME cli_trust_sweep COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_trust_sweep.sh $<TARGET_FILE:pfmd-explorer>
         ${PROJECT_SOURCE_DIR}/cases)
set_tests_properties(cli_trust_sweep PROPERTIES TIMEOUT 600)

# issue 14, results you can trust: identities of parameters, the plan of a run, extrapolated and
# conservative marks, integrity and version checks, the folder lock (cmocka); and end to end (bash):
# stale results after an edit, narrowing, provenance, report status, two sweeps, a damaged store, a full disk
add_executable(test_store_trust test_store_trust.c store_fixture.c)
target_include_directories(test_store_trust PRIVATE ${CMOCKA_INCLUDE_DIR})
target_link_libraries(test_store_trust PRIVATE pfmd_commands SQLite::SQLite3 ${CMOCKA_LIBRARIES} ${MATH_LIBRARY})
add_test(NAME store_trust COMMAND test_store_trust)
add_test(NAME cli_trust_store COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_trust_store.sh $<TARGET_FILE:pfmd-explorer>
         ${PROJECT_SOURCE_DIR}/cases)
set_tests_properties(cli_trust_store PROPERTIES TIMEOUT 600)

# issue 14, reading and command lines: units a trace does not name (inferred only without doubt), plausibility
# warnings, rows with a cell too many, extrapolated speeds, /dev/zero with bounded memory, the fitted
# material's name as YAML, repeated options, one range for speeds and masses, '--'
add_test(NAME cli_trust_io COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_trust_io.sh $<TARGET_FILE:pfmd-explorer>
         ${PROJECT_SOURCE_DIR})
set_tests_properties(cli_trust_io PROPERTIES TIMEOUT 300)

# issue 21, any robot from its URDF: the reader (libxml2) against robots.yaml's DH UR10e (tests/urdf, written by
# tests/urdf/make_ur10e_urdf.py), non-z axes, split and merged links, the Panda, every bad URDF; robots.yaml's
# `urdf:`; and `mass --urdf` end to end (bash)
add_executable(test_urdf test_urdf.c)
target_include_directories(test_urdf PRIVATE ${CMOCKA_INCLUDE_DIR})
target_link_libraries(test_urdf PRIVATE pfmd_commands pfmd_physics ${CMOCKA_LIBRARIES} ${MATH_LIBRARY})
target_compile_definitions(test_urdf PRIVATE PFMD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_test(NAME urdf COMMAND test_urdf)
add_test(NAME cli_urdf COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_urdf.sh $<TARGET_FILE:pfmd-explorer> ${PROJECT_SOURCE_DIR})

# explorer: the sweep on a cluster — mpirun -np 3 equals one process, kill and resume with and without
# mpirun, SIGTERM/SIGINT, a failed rank, --shard K/N and merge (issue 19)
add_test(NAME cli_mpi_sweep COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_mpi_sweep.sh $<TARGET_FILE:pfmd-explorer>)
set_tests_properties(cli_mpi_sweep PROPERTIES TIMEOUT 900)
