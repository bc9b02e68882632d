# plot/: the CLI's charts (`voltra study`'s error-versus-time figure, the histogram charts
# of `render_mode` histogram2d, ...), drawn through cairo. It knows nothing of volumes or
# Vulkan; cairo stays behind its sources.
add_library(voltra_plot STATIC
  axis_drawing.cpp cairo_handle.cpp chart_drawing.cpp chart_layout.cpp chart_text.cpp histogram_chart.cpp
  linear_ticks.cpp log_axis.cpp log_chart.cpp marks.cpp png_file.cpp)
target_include_directories(voltra_plot PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(voltra_plot PUBLIC voltra_core PRIVATE PkgConfig::Cairo)
