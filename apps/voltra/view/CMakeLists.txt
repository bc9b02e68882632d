# `voltra view`: the windowed viewer. The only code that uses GLFW and Dear ImGui.
pkg_check_modules(GLFW REQUIRED IMPORTED_TARGET glfw3)
pkg_check_modules(ImGui REQUIRED IMPORTED_TARGET imgui)

# The viewer's logic without a window or a device: camera moves, the refinement policy,
# transfer-function edits, histograms, scripts, display pixels, the UI scale (unit-tested, also
# under ASan).
add_library(voltra_view_logic STATIC camera_controller.cpp change_paths.cpp display_pixels.cpp histogram_view.cpp
  neighbourhood_edits.cpp ptf_edits.cpp refinement_policy.cpp script.cpp transfer_edits.cpp transition_steps.cpp ui_scale.cpp
  value_bins.cpp)
target_include_directories(voltra_view_logic PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
# voltra_anim: the 2D histogram, its neighbourhood, level borders; voltra_reference: picking on the volume.
target_link_libraries(voltra_view_logic PUBLIC voltra_anim voltra_reference voltra_scene voltra_volume
  nlohmann_json::nlohmann_json)

# Debian ships Dear ImGui's platform and renderer backends as sources only: built here from
# the package's files, as they are (their warnings are not ours).
set(VOLTRA_IMGUI_BACKENDS /usr/share/doc/libimgui-dev/examples/backends)
add_library(voltra_imgui_backends STATIC ${VOLTRA_IMGUI_BACKENDS}/imgui_impl_glfw.cpp
  ${VOLTRA_IMGUI_BACKENDS}/imgui_impl_vulkan.cpp)
target_compile_options(voltra_imgui_backends PRIVATE -w)
target_include_directories(voltra_imgui_backends PUBLIC /usr/include/imgui/backends)
target_link_libraries(voltra_imgui_backends PUBLIC PkgConfig::ImGui PkgConfig::GLFW Vulkan::Vulkan)

add_library(voltra_view STATIC histogram_panel.cpp input_bindings.cpp presenter.cpp rendering_panel.cpp render_levels.cpp status_panel.cpp transition_panel.cpp
  transfer_panel.cpp ui_context.cpp view_command.cpp viewer.cpp window.cpp)
target_include_directories(voltra_view PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(voltra_view PUBLIC voltra_view_logic voltra_render voltra_io voltra_scene voltra_imgui_backends
  CLI11::CLI11)
target_precompile_headers(voltra_view REUSE_FROM voltra_gpu)
