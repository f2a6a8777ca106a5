# What every layer shares and that depends on nothing: the error-message writer and the version.
configure_file(version.h.in ${PROJECT_BINARY_DIR}/base/version.h @ONLY)
add_library(pfmd_base STATIC error.c)
target_include_directories(pfmd_base PUBLIC ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
