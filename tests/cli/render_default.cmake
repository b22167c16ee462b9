cmake_minimum_required(VERSION 3.25)
# speculum render with no scene: the built-in default scene, from a directory with nothing in
# it, to a valid PNG of the requested size.
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")
execute_process(COMMAND "${SPECULUM}" render --size 320x180 -o out.png
                WORKING_DIRECTORY "${WORK_DIR}" RESULT_VARIABLE rc ERROR_VARIABLE err TIMEOUT 120)
if(NOT rc EQUAL 0)
    message(FATAL_ERROR "render failed (${rc}): ${err}")
endif()
file(READ "${WORK_DIR}/out.png" header LIMIT 24 HEX)
# PNG signature, then the IHDR chunk: width 320 (0x140) and height 180 (0xb4).
if(NOT header MATCHES "^89504e470d0a1a0a0000000d4948445200000140000000b4")
    message(FATAL_ERROR "not a 320x180 PNG: ${header}")
endif()
execute_process(COMMAND "${SPECULUM}" bench --size 64x36 --frames 2 --warmup 0
                WORKING_DIRECTORY "${WORK_DIR}" RESULT_VARIABLE rc OUTPUT_VARIABLE json ERROR_VARIABLE err TIMEOUT 120)
if(NOT rc EQUAL 0)
    message(FATAL_ERROR "bench failed (${rc}): ${err}")
endif()
string(JSON frames GET "${json}" frames)
string(JSON timer GET "${json}" timer)
string(JSON median GET "${json}" frame_ms median)
string(JSON scene_ms GET "${json}" passes scene)
if(NOT frames EQUAL 2 OR NOT timer MATCHES "^(gpu|wall)$" OR median LESS_EQUAL 0)
    message(FATAL_ERROR "unexpected bench output: ${json}")
endif()
# The scene pass was timed: a positive number of milliseconds (not 0, null or a string). No upper
# bound: pass times come from frames of their own, timed around each pass (commands.cpp).
if(NOT scene_ms MATCHES "^[0-9]+(\\.[0-9]+)?([eE][-+]?[0-9]+)?$" OR scene_ms LESS_EQUAL 0)
    message(FATAL_ERROR "passes.scene is not a positive time: '${scene_ms}' in ${json}")
endif()
message(STATUS "bench: ${json}")
# Every example scene in scenes/ loads and renders (small, one frame).
file(GLOB examples "${SOURCE_DIR}/scenes/*.json")
list(LENGTH examples count)
if(count LESS 8)
    message(FATAL_ERROR "expected the example scenes in ${SOURCE_DIR}/scenes, found ${count}")
endif()
foreach(scene IN LISTS examples)
    execute_process(COMMAND "${SPECULUM}" render "${scene}" --size 96x54 -o example.png
                    WORKING_DIRECTORY "${WORK_DIR}" RESULT_VARIABLE rc ERROR_VARIABLE err TIMEOUT 120)
    if(NOT rc EQUAL 0)
        message(FATAL_ERROR "example ${scene} failed (${rc}): ${err}")
    endif()
endforeach()
