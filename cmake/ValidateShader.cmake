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
# By default once plain, once with every variant define (MIRROR_SURFACE, FAR_DEPTH, LAYERED,
# LINEAR_OUTPUT). A shader whose variants exclude each other lists them in a line
# "// Variants: A B | C | D" instead: each group between bars is one run; NAME=VALUE gives a define
# its value.
set(runs "" "MIRROR_SURFACE,FAR_DEPTH,LAYERED,LINEAR_OUTPUT")
if(body MATCHES "// Variants: ([^\n]*)")
    string(REPLACE "|" ";" groups "${CMAKE_MATCH_1}")
    set(runs)
    foreach(group IN LISTS groups)
        string(STRIP "${group}" group)
        string(REPLACE " " "," group "${group}")
        list(APPEND runs "${group}")
    endforeach()
endif()
foreach(run IN LISTS runs)
    string(REPLACE "," ";" names "${run}")
    set(defines "")
    foreach(define IN LISTS names)
        string(REPLACE "=" " " define "${define}")  # NAME=VALUE: a define with a value
        string(APPEND defines "#define ${define}\n")
    endforeach()
    file(WRITE "${tmp}" "#version 450 core\n${defines}${common}\n#line 1\n${body}")
    execute_process(COMMAND "${VALIDATOR}" -S ${stage} "${tmp}" RESULT_VARIABLE rc OUTPUT_VARIABLE out
                    ERROR_VARIABLE err)
    if(NOT rc EQUAL 0)
        message(FATAL_ERROR "shader ${name} does not compile with defines {${run}}:\n${out}${err}")
    endif()
endforeach()
file(WRITE "${STAMP}" "ok\n")
