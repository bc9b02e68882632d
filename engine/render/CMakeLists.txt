# render/: passes and the renderer; records commands with gpu/ owners, never creates
# Vulkan objects itself.
add_library(voltra_render STATIC device_volume.cpp error_estimate.cpp raycast_pass.cpp renderer.cpp screen_tiles.cpp
            transfer_table.cpp)
target_link_libraries(voltra_render PUBLIC voltra_gpu voltra_scene voltra_volume voltra_shaders)
target_precompile_headers(voltra_render REUSE_FROM voltra_gpu)
