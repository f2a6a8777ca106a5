cmake_minimum_required(VERSION 3.22)
project(pfmd_explorer VERSION 0.1.0 LANGUAGES C CXX)

# C11 everywhere; C++17 only in the one adapter file per C++ library.
set(CMAKE_C_STANDARD 11)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(PFMD_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(PFMD_WERROR "Treat warnings as errors" OFF)

add_compile_options(-Wall -Wextra)
if(PFMD_WERROR)
  add_compile_options(-Werror)
endif()
if(PFMD_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
# POSIX with XSI: erand48, M_PI, fileno, isatty, sigaction
add_compile_definitions(_XOPEN_SOURCE=700)
# The layers of explorer/ are shared libraries that link the static libraries below them.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

# --- dependencies: Debian packages, each found by its CMake config or pkg-config ---
# Bullet: Debian's double-precision build. Its config file holds paths relative to BULLET_ROOT_DIR.
find_package(Bullet REQUIRED CONFIGS BulletConfig-float64.cmake)
add_library(pfmd_bullet INTERFACE)
target_include_directories(pfmd_bullet INTERFACE ${BULLET_ROOT_DIR}/${BULLET_INCLUDE_DIR})
target_compile_definitions(pfmd_bullet INTERFACE BT_USE_DOUBLE_PRECISION)
foreach(lib BulletDynamics-float64 BulletCollision-float64 LinearMath-float64)
  find_library(PFMD_LIB_${lib} ${lib} HINTS ${BULLET_ROOT_DIR}/${BULLET_LIBRARY_DIRS} REQUIRED)
  target_link_libraries(pfmd_bullet INTERFACE ${PFMD_LIB_${lib}})
endforeach()

find_package(Ceres REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc)
find_package(PNG REQUIRED)
find_package(SQLite3 REQUIRED)
find_package(GSL REQUIRED)  # distributions, Latin hypercube samples, percentiles (study/uncertainty.c)
find_package(OpenMP REQUIRED COMPONENTS C)
find_package(MPI REQUIRED COMPONENTS C)  # Open MPI: sweeps on a cluster (explorer/sweep/sweep_mpi.c)
find_package(cJSON REQUIRED)
find_package(LibXml2 REQUIRED)  # URDF robot descriptions (explorer/io/urdf.c)
find_package(cmocka REQUIRED)  # sets CMOCKA_INCLUDE_DIR, CMOCKA_LIBRARIES
find_package(PkgConfig REQUIRED)
pkg_check_modules(YAML REQUIRED IMPORTED_TARGET yaml-0.1)
pkg_check_modules(NETTLE REQUIRED IMPORTED_TARGET nettle)  # SHA-256 of the results' identities
# UDUNITS-2 ships neither a CMake config nor a pkg-config file in Debian.
find_path(UDUNITS2_INCLUDE_DIR udunits2.h REQUIRED)
find_library(UDUNITS2_LIBRARY udunits2 REQUIRED)
add_library(pfmd_udunits INTERFACE)
target_include_directories(pfmd_udunits INTERFACE ${UDUNITS2_INCLUDE_DIR})
target_link_libraries(pfmd_udunits INTERFACE ${UDUNITS2_LIBRARY})
find_library(MATH_LIBRARY m REQUIRED)

include(CTest)

add_subdirectory(base)
add_subdirectory(physics)
add_subdirectory(fit)
add_subdirectory(vision)
add_subdirectory(explorer)

if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
