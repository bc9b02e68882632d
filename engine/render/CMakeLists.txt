# render/: the device side of a scene (its resources) and the passes of a frame, ordered by
# the renderer; records commands with gpu/ owners, never creates Vulkan objects itself.
add_library(voltra_render STATIC
  arrived_splats.cpp clear_pass.cpp device_volume.cpp error_estimate.cpp error_terms.cpp frame_targets.cpp geometry_layer.cpp
  geometry_output.cpp geometry_params.cpp geometry_passes.cpp image_hazards.cpp layer_composite_pass.cpp line_pass.cpp
  mask_image.cpp raycast_params.cpp raycast_pass.cpp readback_pass.cpp renderer.cpp scene_resources.cpp screen_tiles.cpp
  splat_order.cpp splat_pass.cpp target_error.cpp trajectory_lines.cpp transfer_table.cpp)
target_link_libraries(voltra_render PUBLIC voltra_gpu voltra_plan voltra_scene voltra_volume voltra_shaders)
target_precompile_headers(voltra_render REUSE_FROM voltra_gpu)
