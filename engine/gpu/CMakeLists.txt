# gpu/: the only code that creates and destroys Vulkan objects.
add_library(voltra_gpu STATIC
  allocator.cpp buffer.cpp commands.cpp compute_pipeline.cpp context.cpp frames_in_flight.cpp graphics_pipeline.cpp
  image.cpp overlay_targets.cpp rendering.cpp sampler.cpp shader_interface.cpp specialization_constants.cpp staging.cpp
  swapchain.cpp timestamps.cpp validation_log.cpp)
target_link_libraries(voltra_gpu PUBLIC voltra_core Vulkan::Vulkan)
# Vulkan-Hpp costs ~9 s per translation unit; one precompiled header serves gpu/ and render/.
target_precompile_headers(voltra_gpu PRIVATE vk.hpp)
