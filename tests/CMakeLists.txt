# Tests: unit tests per layer (no GPU) and GPU tests against the CPU reference and closed
# forms, with validation layers on. GPU tests skip where no Vulkan device exists, unless
# VOLTRA_REQUIRE_GPU=1 (scripts/test.sh, CI): then they fail.
find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(voltra_unit_tests
  unit/brick_size_test.cpp unit/bricking_test.cpp unit/reconstruction_test.cpp unit/scene_json_test.cpp unit/transfer_function_test.cpp
  unit/volume_test.cpp unit/preintegration_order_test.cpp unit/sparse_volume_test.cpp
  unit/occupancy_box_test.cpp unit/transfer_ramps_test.cpp unit/scene_plan_test.cpp unit/transition_plan_test.cpp unit/scene_enums_test.cpp
  unit/raycast_params_layout_test.cpp unit/shader_twins_test.cpp unit/line_lighting_test.cpp unit/splat_set_test.cpp unit/splat_stack_test.cpp unit/splat_subset_test.cpp
  unit/geometry_json_test.cpp unit/data_statistics_test.cpp unit/data_defaults_test.cpp unit/label_defaults_test.cpp
  unit/framing_test.cpp unit/anim_attributes_test.cpp unit/anim_curves_test.cpp unit/anim_stagger_test.cpp
  unit/anim_ptf_test.cpp unit/anim_transition_test.cpp unit/animation_json_test.cpp unit/voxel_mask_test.cpp unit/anim_frame_steps_test.cpp
  unit/anim_neighbourhood_test.cpp unit/pick_test.cpp unit/view_neighbourhood_test.cpp
  unit/view_camera_test.cpp unit/view_edits_test.cpp unit/view_refinement_test.cpp unit/view_transition_steps_test.cpp
  unit/view_ui_scale_test.cpp unit/view_ptf_edits_test.cpp)
target_link_libraries(voltra_unit_tests PRIVATE voltra_anim voltra_reference voltra_plan voltra_scene voltra_volume
  voltra_view_logic GTest::gtest_main)
target_include_directories(voltra_unit_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
add_dependencies(voltra_unit_tests voltra_shader_reflection)
target_compile_definitions(voltra_unit_tests PRIVATE VOLTRA_RAYCAST_REFLECTION="${VOLTRA_RAYCAST_REFLECTION}"
  VOLTRA_SOURCE_DIR="${PROJECT_SOURCE_DIR}" VOLTRA_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets")
gtest_discover_tests(voltra_unit_tests DISCOVERY_TIMEOUT 60)

add_library(voltra_test_support STATIC support/error_scenes.cpp support/geometry_reference.cpp
  support/gpu_fixture.cpp support/image_compare.cpp support/scene_builder.cpp)
target_include_directories(voltra_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(voltra_test_support PUBLIC voltra_render voltra_reference voltra_io GTest::gtest)
target_compile_definitions(voltra_test_support PUBLIC
  VOLTRA_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data"
  VOLTRA_BINARY="$<TARGET_FILE:voltra>")
target_precompile_headers(voltra_test_support REUSE_FROM voltra_gpu)

add_executable(voltra_gpu_tests gpu/closed_form_test.cpp gpu/raycaster_reference_test.cpp gpu/reclassify_test.cpp gpu/variant_test.cpp
  gpu/error_estimate_test.cpp gpu/error_sources_test.cpp gpu/extreme_cases_test.cpp gpu/screen_tiles_test.cpp
  gpu/sparse_render_test.cpp gpu/splat_reference_test.cpp gpu/hybrid_test.cpp gpu/transition_test.cpp gpu/highlight_test.cpp gpu/splat_blend_test.cpp gpu/line_test.cpp
  gpu/geometry_extremes_test.cpp gpu/default_scene_test.cpp gpu/arrived_splats_test.cpp gpu/splat_stacks_test.cpp)
target_link_libraries(voltra_gpu_tests PRIVATE voltra_test_support GTest::gtest_main)
target_precompile_headers(voltra_gpu_tests REUSE_FROM voltra_gpu)
gtest_discover_tests(voltra_gpu_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)

# Multi-frame DICOM files (Enhanced MR, RT Dose) written with GDCM, for the I/O and info tests.
add_library(voltra_test_dicom STATIC support/dicom_writer.cpp)
target_include_directories(voltra_test_dicom PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(voltra_test_dicom SYSTEM PRIVATE ${ITKGDCM_INCLUDE_DIRS})
target_link_libraries(voltra_test_dicom PUBLIC glm::glm PRIVATE gdcmMSFF gdcmDSED gdcmCommon)

# Reads videos back through libavformat and libavcodec, for the writer's and animate's tests.
add_library(voltra_test_video STATIC support/video_probe.cpp)
target_include_directories(voltra_test_video PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(voltra_test_video PRIVATE PkgConfig::LibAV)

add_executable(voltra_cli_tests cli/animate_test.cpp cli/assets_test.cpp cli/cli_test.cpp cli/histogram_test.cpp
  cli/info_test.cpp cli/study_test.cpp cli/usage_test.cpp cli/view_test.cpp)
# voltra_anim: the CPU histogram a histogram chart is checked against; voltra_test_video
# reads animate's MP4 back.
target_link_libraries(voltra_cli_tests PRIVATE voltra_test_support voltra_test_dicom voltra_test_video voltra_anim
  PkgConfig::OpenImageIO GTest::gtest_main)
target_compile_definitions(voltra_cli_tests PRIVATE VOLTRA_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets")
target_precompile_headers(voltra_cli_tests REUSE_FROM voltra_gpu)
add_dependencies(voltra_cli_tests voltra)
gtest_discover_tests(voltra_cli_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)

# `voltra study`'s parts without a GPU: the plot module (and the histogram charts), sweeps
# and designs, error metrics, the Pareto front, progress and tables.
add_executable(voltra_study_tests
  plot/chart_layout_test.cpp plot/chart_png_test.cpp plot/histogram_chart_test.cpp plot/log_axis_test.cpp
  study/metrics_test.cpp study/pareto_test.cpp study/sweep_test.cpp)
# OpenImageIO reads the charts' PNGs back.
target_link_libraries(voltra_study_tests PRIVATE voltra_study voltra_plot voltra_histogram_render PkgConfig::OpenImageIO
  GTest::gtest_main)
target_precompile_headers(voltra_study_tests REUSE_FROM voltra_gpu)
gtest_discover_tests(voltra_study_tests DISCOVERY_TIMEOUT 60)

# Volume I/O (engine/io, docs/io.md): every dataset of ../shared/data against its README,
# geometry, formats made in the tests (DICOM series and multi-frame files, NIfTI-2, OpenVDB,
# stacks, legacy VTK, SLC, MINC2, VTK pieces), corrupt variants; the MP4 writer, read back
# through libavformat. No GPU, so that scripts/test.sh can also run it under ASan and UBSan.
add_executable(voltra_io_tests
  io/corrupt_test.cpp io/dataset_test.cpp io/dicom_frames_test.cpp io/dicom_test.cpp io/formats_test.cpp
  io/geometry_test.cpp io/minc_test.cpp io/parsers_test.cpp io/polyline_reader_test.cpp io/slc_test.cpp
  io/video_writer_test.cpp io/vti_pieces_test.cpp io/vtk_legacy_test.cpp)
# libminc2 writes the MINC test files (minc2.h includes HDF5's headers).
target_include_directories(voltra_io_tests SYSTEM PRIVATE ${ITKMINC_INCLUDE_DIRS})
target_link_libraries(voltra_io_tests PRIVATE voltra_io voltra_test_dicom voltra_test_video minc2
  PkgConfig::OpenImageIO GTest::gtest_main)
target_compile_definitions(voltra_io_tests PRIVATE VOLTRA_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data")
gtest_discover_tests(voltra_io_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)

# A smoke render of every dataset from a scene that names only the file (GPU, lavapipe).
add_executable(voltra_io_render_tests io/smoke_render_test.cpp)
target_link_libraries(voltra_io_render_tests PRIVATE voltra_test_support GTest::gtest_main)
target_precompile_headers(voltra_io_render_tests REUSE_FROM voltra_gpu)
gtest_discover_tests(voltra_io_render_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)

# The C++ sources follow .clang-format (scripts/format.sh applies it).
find_program(CLANG_FORMAT clang-format REQUIRED)
add_test(NAME Format.CppSourcesFollowClangFormat COMMAND ${PROJECT_SOURCE_DIR}/scripts/format.sh --check)
