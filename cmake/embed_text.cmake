# voltra_embed_text(TARGET target HEADER name.h SYMBOL kName FILES a.json ...): embeds text
# files in a generated header (build time, regenerated when a file changes) as an array of
# {name, text} pairs, name being the file name without its extension, so that binaries
# carry their data files and never look for them at run time. See embed_text_script.cmake.
set(VOLTRA_EMBED_TEXT_SCRIPT ${CMAKE_CURRENT_LIST_DIR}/embed_text_script.cmake)

function(voltra_embed_text)
  cmake_parse_arguments(ARG "" "TARGET;HEADER;SYMBOL" "FILES" ${ARGN})
  set(out_dir ${CMAKE_CURRENT_BINARY_DIR}/generated)
  set(header ${out_dir}/${ARG_HEADER})
  # The list travels as one argument: ';' would split it on the command line.
  string(REPLACE ";" "|" files "${ARG_FILES}")
  add_custom_command(
    OUTPUT ${header}
    COMMAND ${CMAKE_COMMAND} -DOUTPUT=${header} -DSYMBOL=${ARG_SYMBOL} "-DFILES=${files}"
            -P ${VOLTRA_EMBED_TEXT_SCRIPT}
    DEPENDS ${ARG_FILES} ${VOLTRA_EMBED_TEXT_SCRIPT}
    COMMENT "embedding ${ARG_HEADER}"
    VERBATIM)
  add_custom_target(${ARG_TARGET}_header DEPENDS ${header})
  add_library(${ARG_TARGET} INTERFACE)
  add_dependencies(${ARG_TARGET} ${ARG_TARGET}_header)
  target_include_directories(${ARG_TARGET} INTERFACE ${out_dir})
endfunction()
