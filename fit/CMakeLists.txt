# Parameter identification with Ceres (design.md §2). No Bullet: the forward model is a C callback.
add_library(pfmd_fit STATIC
  fit.c
  fit_quality.c
  fit_ceres.cpp)   # the only C++ file of fit/: the Ceres adapter
target_include_directories(pfmd_fit PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(pfmd_fit PRIVATE Ceres::ceres PUBLIC pfmd_base ${MATH_LIBRARY})
