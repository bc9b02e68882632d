# study/: the parts of `voltra study` that tests reach directly: sweeps and designs, error
# metrics, the Pareto front, progress, references and their cache, peers, tables, chart.
add_library(voltra_study STATIC
  image_error.cpp image_file.cpp machine_info.cpp pareto.cpp peers.cpp progress.cpp reference.cpp results.cpp
  study_chart.cpp sweep.cpp target_picks.cpp text_file.cpp)
target_include_directories(voltra_study PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(voltra_study PUBLIC voltra_plot voltra_render voltra_reference voltra_io voltra_scene
  PRIVATE PkgConfig::OpenImageIO)
target_precompile_headers(voltra_study REUSE_FROM voltra_gpu)
