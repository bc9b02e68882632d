# GLSL sources compiled to SPIR-V at build time and embedded (cmake/shaders.cmake).
voltra_add_shaders(TARGET voltra_shaders SOURCES raycast.comp)
file(GLOB_RECURSE shader_includes CONFIGURE_DEPENDS lib/*.glsl shared/*.h)
target_include_directories(voltra_shaders INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
# The headers compiled by both C++ and GLSL (shared/), for code that needs the constants
# and structs but not the SPIR-V.
add_library(voltra_shader_interface INTERFACE)
target_include_directories(voltra_shader_interface INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
