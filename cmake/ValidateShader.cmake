# Validates one shader the way the library compiles it: the "#version" line and the shared header
# come first (see src/gl/program.cpp), variant defines are all switched on so that every branch
# is checked.
get_filename_component(dir "${SHADER}" DIRECTORY)
get_filename_component(ext "${SHADER}" LAST_EXT)
file(READ "${dir}/common.glsl" common)
file(READ "${SHADER}" body)
string(REPLACE "." "" stage "${ext}")
get_filename_component(name "${SHADER}" NAME)
set(tmp "${STAMP}.${stage}")
# Once plain, once with every variant define (MIRROR_SURFACE, FAR_DEPTH, LAYERED, LINEAR_OUTPUT).
foreach(defines "" "#define MIRROR_SURFACE\n#define FAR_DEPTH\n#define LAYERED\n#define LINEAR_OUTPUT\n")
    file(WRITE "${tmp}" "#version 450 core\n${defines}${common}\n#line 1\n${body}")
    execute_process(COMMAND "${VALIDATOR}" -S ${stage} "${tmp}" RESULT_VARIABLE rc OUTPUT_VARIABLE out
                    ERROR_VARIABLE err)
    if(NOT rc EQUAL 0)
        message(FATAL_ERROR "shader ${name} does not compile:\n${out}${err}")
    endif()
endforeach()
file(WRITE "${STAMP}" "ok\n")
