# anim/: the transition model on the CPU (docs/transitions.md): voxel attributes and levels,
# histograms and representation frames, Bezier trajectories, polygon weights, staggering,
# parameter transfer functions and the per-frame state. Double precision; no Vulkan.
add_library(voltra_anim STATIC
  histogram.cpp levels.cpp neighbourhood.cpp polygon_weights.cpp ptf.cpp representation.cpp stagger.cpp trajectory.cpp transition.cpp
  voxel_attributes.cpp)
target_link_libraries(voltra_anim PUBLIC voltra_scene voltra_volume voltra_core)
# For the CLI's outputs: a histogram as the data of a chart (render_mode histogram2d, ...)
# and the steps k of `voltra animate`'s frames.
target_sources(voltra_anim PRIVATE frame_steps.cpp histogram_image.cpp)
