# voltra_add_shaders(TARGET target SOURCES a.comp ...): compiles GLSL to SPIR-V with
# glslangValidator at build time and embeds each module as a uint32_t array in a generated
# header (shaders/<name>_<stage>.spv.h, symbol k<Name><Stage>Spirv), so binaries carry
# their shaders and never look for files at run time.
# The Vulkan version gpu::Context requires (VK_API_VERSION_1_3 in engine/gpu/context.cpp).
set(VOLTRA_SHADER_TARGET_ENV vulkan1.3)
# Debug builds keep the source and names in the SPIR-V (-g) for RenderDoc and the validation
# layers' messages; the others are size-optimized.
option(VOLTRA_SHADER_DEBUG_INFO "Compile shaders with debug information (-g), unoptimized" OFF)
if(VOLTRA_SHADER_DEBUG_INFO OR CMAKE_BUILD_TYPE STREQUAL "Debug")
  set(VOLTRA_SHADER_FLAGS -g -Od)
else()
  set(VOLTRA_SHADER_FLAGS -Os)
endif()

function(voltra_add_shaders)
  cmake_parse_arguments(ARG "" "TARGET" "SOURCES" ${ARGN})
  set(out_dir ${CMAKE_CURRENT_BINARY_DIR}/generated)
  file(MAKE_DIRECTORY ${out_dir}/shaders)
  set(headers)
  foreach(src ${ARG_SOURCES})
    get_filename_component(name ${src} NAME_WE)
    get_filename_component(ext ${src} LAST_EXT)
    string(SUBSTRING ${ext} 1 -1 stage)
    set(header ${out_dir}/shaders/${name}_${stage}.spv.h)
    # Symbol: raycast.comp -> kRaycastCompSpirv
    string(REPLACE "_" ";" parts "${name}_${stage}")
    set(symbol "k")
    foreach(part ${parts})
      string(SUBSTRING ${part} 0 1 first)
      string(TOUPPER ${first} first)
      string(SUBSTRING ${part} 1 -1 rest)
      string(APPEND symbol "${first}${rest}")
    endforeach()
    string(APPEND symbol "Spirv")
    add_custom_command(
      OUTPUT ${header}
      COMMAND ${GLSLANG_VALIDATOR} --target-env ${VOLTRA_SHADER_TARGET_ENV} ${VOLTRA_SHADER_FLAGS} --quiet
              -I${CMAKE_CURRENT_SOURCE_DIR}
              --vn ${symbol} --depfile ${header}.d
              -o ${header} ${CMAKE_CURRENT_SOURCE_DIR}/${src}
      DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${src}
      DEPFILE ${header}.d
      COMMENT "glslang ${src}"
      VERBATIM)
    list(APPEND headers ${header})
  endforeach()
  add_custom_target(${ARG_TARGET}_spirv DEPENDS ${headers})
  add_library(${ARG_TARGET} INTERFACE)
  add_dependencies(${ARG_TARGET} ${ARG_TARGET}_spirv)
  target_include_directories(${ARG_TARGET} INTERFACE ${out_dir})
endfunction()
