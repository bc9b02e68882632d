# The voltra command line: render, bench.
add_executable(voltra main.cpp bench_command.cpp render_command.cpp report.cpp scene_setup.cpp)
target_link_libraries(voltra PRIVATE voltra_render voltra_io voltra_scene CLI11::CLI11)
target_precompile_headers(voltra REUSE_FROM voltra_gpu)
