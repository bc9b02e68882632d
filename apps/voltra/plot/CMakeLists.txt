# plot/: a small raster plotting module for the CLI's charts (`voltra study`): a float RGBA
# canvas with anti-aliased primitives, an embedded bitmap font and a log-log chart. It
# knows nothing of volumes or Vulkan; saving the canvas is the caller's business.
add_library(voltra_plot STATIC canvas.cpp bitmap_font.cpp log_chart.cpp log_axis.cpp)
target_include_directories(voltra_plot PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
