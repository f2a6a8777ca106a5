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

