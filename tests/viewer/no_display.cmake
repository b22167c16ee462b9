# Without a display the viewer exits non-zero with a message that points to speculum render.
cmake_minimum_required(VERSION 3.25)
execute_process(COMMAND ${CMAKE_COMMAND} -E env --unset=DISPLAY --unset=WAYLAND_DISPLAY "${SPECULUM}" view
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 60)
if(rc EQUAL 0)
    message(FATAL_ERROR "speculum view without a display exited 0: ${out}${err}")
endif()
if(NOT err MATCHES "speculum render" OR NOT err MATCHES "display")
    message(FATAL_ERROR "the message does not explain the missing display: ${err}")
endif()
message(STATUS "exit ${rc}: ${err}")
