# Charts and maps drawn with OpenCV, returned as PNG bytes in memory (design.md §2: no file I/O here).
# C11 everywhere except chart_opencv.cpp, the one OpenCV adapter.
add_library(pfmd_vision STATIC
  chart.c          # figure state and the public calls of chart.h
  figure.c         # the figure model: statuses, messages, owned copies
  series.c         # the series calls of chart.h: validated and copied series
  draw.c           # layout and display list
  draw_ctx.c
  draw_place.c
  draw_path.c
  draw_layout.c
  draw_series.c
  draw_labels.c
  draw_frame.c
  ticks.c          # round-number ticks and axis transforms
  contour.c        # marching squares
  text.c           # text runs, super/subscripts, glyphs the Hershey fonts lack
  colormap.c       # viridis and RdBu
  arena.c          # bump allocator of one drawing
  chart_opencv.cpp)  # the only C++ file of vision/: measures text and rasterises
target_include_directories(pfmd_vision PUBLIC ${PROJECT_SOURCE_DIR})
target_include_directories(pfmd_vision PRIVATE ${OpenCV_INCLUDE_DIRS})
target_link_libraries(pfmd_vision PRIVATE ${OpenCV_LIBS} PUBLIC ${MATH_LIBRARY})

# Tests (the top level includes CTest before the modules).
if(BUILD_TESTING)
  add_executable(test_vision tests/test_vision.c)
  target_include_directories(test_vision PRIVATE ${CMOCKA_INCLUDE_DIR})
  target_link_libraries(test_vision PRIVATE pfmd_vision ${CMOCKA_LIBRARIES} ${MATH_LIBRARY})
  add_test(NAME vision COMMAND test_vision)

  # vis_demo OUTDIR: writes sample charts to look at (the file writing lives in the demo, not in vision/)
  add_executable(vis_demo tests/vis_demo.c)
  target_link_libraries(vis_demo PRIVATE pfmd_vision ${MATH_LIBRARY})
  add_test(NAME vision_demo COMMAND vis_demo ${CMAKE_CURRENT_BINARY_DIR}/demo)
endif()
