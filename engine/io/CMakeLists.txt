# io/: file formats. The only place the I/O libraries are included. No Vulkan.
add_library(voltra_io STATIC image_writer.cpp raw_reader.cpp volume_source.cpp)
target_link_libraries(voltra_io PUBLIC voltra_volume voltra_scene PRIVATE PkgConfig::OpenImageIO)
