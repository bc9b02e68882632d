# plan/: per-scene policy as pure functions of the scene, the volume and the device's limits
# (brick size, atlas layout and encodings, the raycaster's variant), decided before any
# GPU resource exists. No Vulkan: it is tested without a device.
add_library(voltra_plan STATIC classification_tables.cpp line_colors.cpp raycast_variant.cpp scene_plan.cpp
  splat_set.cpp splat_stacks.cpp splat_subset.cpp transition_plan.cpp)
target_link_libraries(voltra_plan PUBLIC voltra_anim voltra_scene voltra_volume voltra_shader_interface)
