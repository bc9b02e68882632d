# volume/: volumes, transfer functions, bricking and empty space on the CPU. No Vulkan.
add_library(voltra_volume STATIC
  brick_size.cpp bricking.cpp column_extrema.cpp contributing_bounds.cpp empty_space.cpp generate.cpp label_map.cpp
  preintegration.cpp transfer_function.cpp transfer_ramps.cpp value_histogram.cpp volume.cpp voxel_mask.cpp
  voxel_type.cpp)
target_link_libraries(voltra_volume PUBLIC voltra_core)
