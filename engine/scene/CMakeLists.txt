# scene/: the scene file, validated. No Vulkan.
add_library(voltra_scene STATIC ray_geometry.cpp scene.cpp scene_json.cpp view_frame.cpp)
target_link_libraries(voltra_scene PUBLIC voltra_volume nlohmann_json::nlohmann_json)
