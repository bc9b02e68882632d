# reference/: the CPU double-precision twin of every shader formula. No Vulkan.
add_library(voltra_reference STATIC reference_renderer.cpp sampling.cpp)
target_link_libraries(voltra_reference PUBLIC voltra_scene voltra_volume)
