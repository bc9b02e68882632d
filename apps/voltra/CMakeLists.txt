# The voltra command line: render, animate, bench, info, presets, study, view.
add_subdirectory(plot)
add_subdirectory(study)
add_subdirectory(view)
# The histogram render modes' charts (no Vulkan), a library so that tests reach it.
add_library(voltra_histogram_render STATIC histogram_render.cpp)
target_include_directories(voltra_histogram_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(voltra_histogram_render PUBLIC voltra_anim voltra_plot)
add_executable(voltra main.cpp animate_command.cpp bench_command.cpp bench_graphics.cpp frame_progress.cpp frame_sink.cpp
  histogram_command.cpp info_command.cpp presets_command.cpp render_command.cpp report.cpp scene_setup.cpp
  study_command.cpp)
target_link_libraries(voltra PRIVATE voltra_study voltra_view voltra_histogram_render voltra_render voltra_io voltra_scene
  CLI11::CLI11)
target_precompile_headers(voltra REUSE_FROM voltra_gpu)
