# reference/: the CPU double-precision twin of every shader formula, one file per shader
# include it mirrors (shaders/lib). No Vulkan.
add_library(voltra_reference STATIC blend_modes.cpp classified_sample.cpp highlight.cpp isosurface.cpp pick.cpp reference_renderer.cpp sampling.cpp
            splat_reference.cpp trace_context.cpp voxel_mask_sampling.cpp)
target_link_libraries(voltra_reference PUBLIC voltra_scene voltra_volume)
