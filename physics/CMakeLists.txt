# The impact model. Knows nothing of files, formats or the user (design.md §2).
add_library(pfmd_physics STATIC
  model.c
  trace.c
  device.c
  simulate.c
  stop_phase.c
  conversion.c
  linearity.c
  robot_mass.c
  world_bullet.cpp)   # the only C++ file of physics/: the Bullet adapter
target_include_directories(pfmd_physics PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(pfmd_physics PRIVATE pfmd_bullet PUBLIC pfmd_base ${MATH_LIBRARY})
