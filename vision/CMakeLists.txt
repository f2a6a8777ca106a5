# Charts and maps drawn with OpenCV, returned as PNG bytes in memory (design.md §2: no file I/O here).
# C11 everywhere except chart_opencv.cpp, the one OpenCV adapter. One public header, chart.h (with the
# plain types of types.h); what may include what: vision/README.md. Tests: tests/vision (tests/CMakeLists.txt).
add_library(pfmd_vision STATIC
  chart.c          # the public calls of chart.h on figures, axes, styles and themes, and those that draw
  series.c         # the series calls of chart.h: validated and copied into the model
  figure.c         # the figure model (figure.h): statuses, messages, owned copies, freeing
  ticks.c          # round-number ticks and axis transforms
  contour.c        # marching squares
  draw.c           # the drawing (draw.h): the order of one axes' and one figure's drawing
  draw_ctx.c       # the drawing context, one axes' layout, boxes, display-list ops
  draw_place.c     # occupancy grid and the cost of a label's place
  draw_path.c      # clipping, dashes, filled polygons, markers
  draw_layout.c    # axis ranges and the layout of titles, labels, ticks, legend, colour bar, plot
  draw_series.c    # every kind of series as ops, in layers
  draw_labels.c    # text annotations, reference-line and contour labels, legend, notes
  draw_frame.c     # grid, frame, ticks, axis labels, colour bar
  text.c           # text runs, super/subscripts, glyphs the Hershey fonts lack
  colormap.c       # viridis and RdBu
  arena.c          # bump allocator of one drawing
  svg.c            # the SVG backend: the display list as an SVG document
  png.c            # PNG encoding with libpng (not OpenCV's imgcodecs: it drags GDAL into every start)
  chart_opencv.cpp)  # the only C++ file of vision/: measures text and rasterises (internal.h)
target_include_directories(pfmd_vision PUBLIC ${PROJECT_SOURCE_DIR})
target_include_directories(pfmd_vision PRIVATE ${OpenCV_INCLUDE_DIRS})
target_link_libraries(pfmd_vision PRIVATE ${OpenCV_LIBS} PNG::PNG PkgConfig::NETTLE PUBLIC ${MATH_LIBRARY})
