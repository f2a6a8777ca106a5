# tests/fuzz: libFuzzer harnesses for the trace reader, the cases/study loaders, the unit parser and the URDF
# reader.
#
# Built only with -DPFMD_FUZZ=ON and clang as the C compiler (libFuzzer is clang's), e.g.
#   CC=clang cmake -S . -B build-fuzz -DPFMD_FUZZ=ON
#   cmake --build build-fuzz --target fuzz_trace_read fuzz_cases fuzz_units fuzz_urdf
#   tests/fuzz/run.sh build-fuzz 30
# The code under test is compiled again here with coverage instrumentation and ASan/UBSan, whatever
# flags the rest of the build uses. CTest replays each seed corpus (regressions included) once.
option(PFMD_FUZZ "Build the libFuzzer harnesses in tests/fuzz (needs clang)" OFF)
if(NOT PFMD_FUZZ)
  return()
endif()
if(NOT CMAKE_C_COMPILER_ID MATCHES "Clang")
  message(WARNING "PFMD_FUZZ needs clang as the C compiler (configure with CC=clang): fuzz harnesses not built")
  return()
endif()

set(PFMD_FUZZ_SANITIZERS -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)

# The code the harnesses reach, instrumented for libFuzzer's coverage feedback.
add_library(pfmd_fuzz_code STATIC
  ${PROJECT_SOURCE_DIR}/explorer/io/trace_read.c
  ${PROJECT_SOURCE_DIR}/explorer/io/urdf.c
  ${PROJECT_SOURCE_DIR}/explorer/study/yaml_doc.c
  ${PROJECT_SOURCE_DIR}/explorer/study/case_file.c
  ${PROJECT_SOURCE_DIR}/explorer/study/cases_body.c
  ${PROJECT_SOURCE_DIR}/explorer/study/cases_device.c
  ${PROJECT_SOURCE_DIR}/explorer/study/cases_robot.c
  ${PROJECT_SOURCE_DIR}/explorer/study/robot_payload.c
  ${PROJECT_SOURCE_DIR}/explorer/study/study.c
  ${PROJECT_SOURCE_DIR}/explorer/study/study_published.c
  ${PROJECT_SOURCE_DIR}/explorer/study/study_expand.c
  ${PROJECT_SOURCE_DIR}/explorer/study/study_vary.c
  ${PROJECT_SOURCE_DIR}/explorer/study/study_uncertainty.c
  ${PROJECT_SOURCE_DIR}/explorer/study/model_params.c
  ${PROJECT_SOURCE_DIR}/explorer/study/uncertainty.c
  ${PROJECT_SOURCE_DIR}/explorer/study/cases.c
  ${PROJECT_SOURCE_DIR}/explorer/study/mechanism_table.c
  ${PROJECT_SOURCE_DIR}/explorer/cli/units.c
  ${PROJECT_SOURCE_DIR}/explorer/cli/cli.c
  ${PROJECT_SOURCE_DIR}/explorer/store/method.c
  ${PROJECT_SOURCE_DIR}/physics/trace.c
  ${PROJECT_SOURCE_DIR}/physics/model.c
  ${PROJECT_SOURCE_DIR}/physics/robot_mass.c)
target_include_directories(pfmd_fuzz_code PUBLIC ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
target_compile_options(pfmd_fuzz_code PRIVATE -fsanitize=fuzzer-no-link ${PFMD_FUZZ_SANITIZERS})
target_compile_definitions(pfmd_fuzz_code PRIVATE PFMD_CASES_DIR="${PROJECT_SOURCE_DIR}/cases")
# pfmd_physics (not instrumented) supplies the Bullet adapter robot_mass.c calls.
target_link_libraries(pfmd_fuzz_code PUBLIC pfmd_udunits PkgConfig::YAML LibXml2::LibXml2 GSL::gsl pfmd_physics ${MATH_LIBRARY})

# seeds.txt: the seeds each harness takes from the repository's cases/ and tests/ besides corpus/.
file(STRINGS ${CMAKE_CURRENT_SOURCE_DIR}/seeds.txt seed_lines REGEX "^fuzz_")
foreach(harness fuzz_trace_read fuzz_cases fuzz_units fuzz_urdf)
  file(GLOB inputs ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${harness}/*)
  foreach(line IN LISTS seed_lines)
    separate_arguments(words UNIX_COMMAND "${line}")
    list(POP_FRONT words name)
    if(name STREQUAL harness)
      foreach(glob IN LISTS words)
        file(GLOB more ${PROJECT_SOURCE_DIR}/${glob})
        list(APPEND inputs ${more})
      endforeach()
    endif()
  endforeach()
  add_executable(${harness} ${harness}.c)
  target_compile_options(${harness} PRIVATE -fsanitize=fuzzer ${PFMD_FUZZ_SANITIZERS})
  target_link_options(${harness} PRIVATE -fsanitize=fuzzer ${PFMD_FUZZ_SANITIZERS})
  target_link_libraries(${harness} PRIVATE pfmd_fuzz_code stdc++)
  # clang links (libFuzzer's driver), also when the C++ compiler is g++; stdc++ for the Bullet adapter
  set_target_properties(${harness} PROPERTIES LINKER_LANGUAGE C)
  # Regression: every seed (found crashes are kept in corpus/) runs once, read-only: files, not folders.
  add_test(NAME ${harness}_corpus COMMAND ${harness} ${inputs})
endforeach()
