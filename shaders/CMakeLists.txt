# GLSL sources compiled to SPIR-V at build time and embedded (cmake/shaders.cmake).
voltra_add_shaders(TARGET voltra_shaders SOURCES
  raycast.comp layer_composite.comp
  splat.vert splat_transition.vert splat_layer.frag splat_oit.frag splat_over.frag
  splat_stack.vert splat_stack_layer.frag splat_stack_oit.frag splat_stack_over.frag
  line.vert line_layer.frag line_oit.frag line_over.frag trajectory_lines.comp)
file(GLOB_RECURSE shader_includes CONFIGURE_DEPENDS lib/*.glsl shared/*.h)
target_include_directories(voltra_shaders INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
# The headers compiled by both C++ and GLSL (shared/), for code that needs the constants
# and structs but not the SPIR-V.
add_library(voltra_shader_interface INTERFACE)
target_include_directories(voltra_shader_interface INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
# glslang's reflection of raycast.comp (uniform offsets), which a unit test compares with
# the C++ struct's offsets (tests/unit/raycast_params_layout_test.cpp).
set(raycast_reflection ${CMAKE_CURRENT_BINARY_DIR}/generated/raycast_comp.reflection.txt)
add_custom_command(
  OUTPUT ${raycast_reflection}
  COMMAND ${GLSLANG_VALIDATOR} -q --target-env ${VOLTRA_SHADER_TARGET_ENV} -I${CMAKE_CURRENT_SOURCE_DIR}
          ${CMAKE_CURRENT_SOURCE_DIR}/raycast.comp > ${raycast_reflection}
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/raycast.comp ${shader_includes}
  COMMENT "glslang reflection of raycast.comp"
  VERBATIM)
add_custom_target(voltra_shader_reflection DEPENDS ${raycast_reflection})
set(VOLTRA_RAYCAST_REFLECTION ${raycast_reflection} PARENT_SCOPE)
