# GLSL sources compiled to SPIR-V at build time and embedded (cmake/shaders.cmake).
voltra_add_shaders(TARGET voltra_shaders SOURCES raycast.comp)
file(GLOB_RECURSE shader_includes CONFIGURE_DEPENDS lib/*.glsl shared/*.h)
target_include_directories(voltra_shaders INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
