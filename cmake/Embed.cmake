# speculum_embed(OUTPUT <cpp> ENTRIES <name>=<file>...)
# Generates a C++ source holding the files under the given names (see tools/embed.cpp).
function(speculum_embed)
    cmake_parse_arguments(ARG "" "OUTPUT" "ENTRIES" ${ARGN})
    set(files)
    foreach(entry IN LISTS ARG_ENTRIES)
        string(REGEX REPLACE "^[^=]*=" "" file "${entry}")
        list(APPEND files "${file}")
    endforeach()
    add_custom_command(
        OUTPUT "${ARG_OUTPUT}"
        COMMAND speculum_embed_tool "${ARG_OUTPUT}" ${ARG_ENTRIES}
        DEPENDS speculum_embed_tool ${files}
        COMMENT "Embedding resources into ${ARG_OUTPUT}"
        VERBATIM)
endfunction()

# speculum_validate_shaders(TARGET <name> FILES <files...>): glslangValidator at build time,
# so that a shader typo breaks the build, not a run.
function(speculum_validate_shaders)
    cmake_parse_arguments(ARG "" "TARGET" "FILES" ${ARGN})
    find_program(GLSLANG_VALIDATOR glslangValidator)
    if(NOT GLSLANG_VALIDATOR)
        message(STATUS "glslangValidator not found: shaders are checked at run time only")
        return()
    endif()
    set(stamps)
    foreach(file IN LISTS ARG_FILES)
        get_filename_component(ext "${file}" LAST_EXT)
        if(NOT ext MATCHES "^\\.(vert|frag|geom)$")
            continue()
        endif()
        get_filename_component(name "${file}" NAME)
        set(stamp "${CMAKE_CURRENT_BINARY_DIR}/shader-check/${name}.ok")
        add_custom_command(
            OUTPUT "${stamp}"
            COMMAND "${CMAKE_COMMAND}" -DVALIDATOR=${GLSLANG_VALIDATOR} -DSHADER=${file}
                    -DSTAMP=${stamp} -P "${PROJECT_SOURCE_DIR}/cmake/ValidateShader.cmake"
            DEPENDS "${file}" ${ARG_FILES} "${PROJECT_SOURCE_DIR}/cmake/ValidateShader.cmake"
            COMMENT "Validating ${name}"
            VERBATIM)
        list(APPEND stamps "${stamp}")
    endforeach()
    add_custom_target(${ARG_TARGET} ALL DEPENDS ${stamps})
endfunction()
