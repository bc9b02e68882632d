# scene/: the scene file, validated, and the transfer-function presets it can name. No Vulkan.
# The presets are assets/presets/*.json, embedded at build time (a new file reconfigures).
file(GLOB preset_files CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/assets/presets/*.json)
voltra_embed_text(TARGET voltra_preset_texts HEADER scene/embedded_presets.h SYMBOL kPresetFiles FILES ${preset_files})
add_library(voltra_scene STATIC animation_json.cpp data_defaults.cpp framing.cpp geometry_json.cpp label_transfer.cpp
  output_precision.cpp placement.cpp presets.cpp ray_geometry.cpp scene.cpp scene_json.cpp view_frame.cpp)
target_link_libraries(voltra_scene PUBLIC voltra_volume nlohmann_json::nlohmann_json PRIVATE voltra_preset_texts)
