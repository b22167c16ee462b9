# Shared by the command-line case files: run speculum, expect one clear failure, nothing written.
# Each case file is run by ctest as: cmake -DSPECULUM=... -DSOURCE_DIR=... -DWORK_DIR=... -P FILE
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")
set(failures 0)

function(write name text)
    file(WRITE "${WORK_DIR}/${name}" "${text}")
endfunction()

# expect_error(<case name> <regex the message must match> <args...>): a non-zero exit within
# 20 seconds (a hang fails), a message matching the pattern, and no image file left behind.
# Without -o among the arguments, -o WORK_DIR/<case name>.png is added.
function(expect_error name pattern)
    set(args ${ARGN})
    if(NOT "-o" IN_LIST args)
        list(APPEND args -o "${WORK_DIR}/${name}.png")
    endif()
    execute_process(COMMAND "${SPECULUM}" ${args}
                    RESULT_VARIABLE rc OUTPUT_VARIABLE stdout ERROR_VARIABLE stderr
                    WORKING_DIRECTORY "${WORK_DIR}" TIMEOUT 20)
    set(ok TRUE)
    if(rc EQUAL 0)
        message(SEND_ERROR "${name}: exit code 0, expected failure")
        set(ok FALSE)
    elseif(NOT rc EQUAL 1)
        message(SEND_ERROR "${name}: exit code '${rc}', expected 1 (a crash, a hang or an internal error)")
        set(ok FALSE)
    endif()
    if(NOT stderr MATCHES "${pattern}")
        message(SEND_ERROR "${name}: message does not match '${pattern}':\n${stderr}")
        set(ok FALSE)
    endif()
    if(stderr MATCHES "internal error|json\\.exception|terminate called")
        message(SEND_ERROR "${name}: the message leaks an internal error:\n${stderr}")
        set(ok FALSE)
    endif()
    file(GLOB_RECURSE leftovers "${WORK_DIR}/*.png*" "${WORK_DIR}/*.jpg*" "${WORK_DIR}/*.tmp-*")
    if(leftovers)
        message(SEND_ERROR "${name}: left a file behind: ${leftovers}")
        file(REMOVE ${leftovers})
        set(ok FALSE)
    endif()
    if(ok)
        message(STATUS "ok: ${name}: ${stderr}")
    else()
        math(EXPR f "${failures} + 1")
        set(failures ${f} PARENT_SCOPE)
    endif()
endfunction()

# finish(): fails the test when any case failed.
macro(finish)
    if(failures GREATER 0)
        message(FATAL_ERROR "${failures} case(s) failed")
    endif()
endmacro()
