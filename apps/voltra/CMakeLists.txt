# The voltra command line: render, bench, info, presets, study, view.
add_subdirectory(plot)
add_subdirectory(study)
add_subdirectory(view)
add_executable(voltra main.cpp bench_command.cpp bench_graphics.cpp info_command.cpp presets_command.cpp render_command.cpp report.cpp scene_setup.cpp study_command.cpp)
target_link_libraries(voltra PRIVATE voltra_study voltra_view voltra_render voltra_io voltra_scene CLI11::CLI11)
target_precompile_headers(voltra REUSE_FROM voltra_gpu)
