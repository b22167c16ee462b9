cmake_minimum_required(VERSION 3.25)
# `speculum trace`: every bad option refused before any work (exit 1, a message naming the
# option, nothing written), and a tiny trace that writes a PNG and a linear OpenEXR.
include("${CMAKE_CURRENT_LIST_DIR}/common.cmake")

write(small.json [=[{"camera": {"position": [0, 1, 4], "target": [0, 0, 0]},
  "objects": [{"name": "ball", "shape": "sphere", "material": {"metallic": 1, "roughness": 0.2}},
              {"name": "mirror", "shape": "quad", "size": [3, 2], "transform": {"translate": [0, 0, -1]},
               "mirror": {}}]}]=])

# No .exr may be left behind either (expect_error looks for images and temporaries).
function(expect_trace_error name pattern)
    expect_error(${name} "${pattern}" trace small.json ${ARGN})
    file(GLOB_RECURSE exr "${WORK_DIR}/*.exr*")
    if(exr)
        message(SEND_ERROR "${name}: left ${exr}")
        file(REMOVE ${exr})
        math(EXPR f "${failures} + 1")
        set(failures ${f} PARENT_SCOPE)
    endif()
    set(failures ${failures} PARENT_SCOPE)
endfunction()

expect_trace_error(spp_zero "--spp: expected 1 to 65536" --spp 0 -o "${WORK_DIR}/a.png")
expect_trace_error(spp_huge "--spp: expected 1 to 65536" --spp 100000000 -o "${WORK_DIR}/a.png")
expect_trace_error(size_zero "--size: " --size 0x0 -o "${WORK_DIR}/a.png")
expect_trace_error(threads_negative "--threads: expected 0 to 1024" --threads -1 -o "${WORK_DIR}/a.png")
expect_trace_error(depth_too_deep "--max-depth: expected -1 to 16" --max-depth 17 -o "${WORK_DIR}/a.png")
expect_trace_error(no_such_dir "no/such/dir/x.png" -o no/such/dir/x.png)
expect_trace_error(no_such_dir_exr "no/such/dir/x.exr" -o no/such/dir/x.exr)
expect_trace_error(text_output "-o: expected a .png, .jpg or .exr" -o out.txt)
expect_trace_error(exr_float_png "--exr-float" --exr-float -o "${WORK_DIR}/a.png")
expect_error(missing_scene "missing.json" trace missing.json -o "${WORK_DIR}/a.png")
# Not created either: the file a refused command names.
if(EXISTS "${WORK_DIR}/out.txt")
    message(SEND_ERROR "text_output: wrote out.txt")
    math(EXPR failures "${failures} + 1")
endif()

# A tiny trace, PNG then half and float EXR.
foreach(out IN ITEMS tiny.png tiny.exr tiny_float.exr)
    set(extra "")
    if(out STREQUAL "tiny_float.exr")
        set(extra --exr-float)
    endif()
    execute_process(COMMAND "${SPECULUM}" trace small.json --size 32x18 --spp 1 -o ${out} ${extra}
                    RESULT_VARIABLE rc ERROR_VARIABLE err WORKING_DIRECTORY "${WORK_DIR}" TIMEOUT 60)
    if(NOT rc EQUAL 0 OR NOT EXISTS "${WORK_DIR}/${out}")
        message(SEND_ERROR "${out}: expected a written file, got exit '${rc}': ${err}")
        math(EXPR failures "${failures} + 1")
    elseif(NOT err MATCHES "wrote ${out} \\(32x18, 1 spp, .* M rays in .* s, .* M rays/s, [0-9]+ threads?\\)")
        message(SEND_ERROR "${out}: no summary line: ${err}")
        math(EXPR failures "${failures} + 1")
    else()
        message(STATUS "ok: ${out}: ${err}")
    endif()
endforeach()
file(READ "${WORK_DIR}/tiny.png" png_magic LIMIT 4 HEX)
file(READ "${WORK_DIR}/tiny.exr" exr_magic LIMIT 4 HEX)
if(NOT png_magic STREQUAL "89504e47" OR NOT exr_magic STREQUAL "762f3101")
    message(SEND_ERROR "signatures: PNG ${png_magic}, EXR ${exr_magic}")
    math(EXPR failures "${failures} + 1")
endif()
file(SIZE "${WORK_DIR}/tiny.exr" half_size)
file(SIZE "${WORK_DIR}/tiny_float.exr" float_size)
if(NOT float_size GREATER half_size)
    message(SEND_ERROR "--exr-float: ${float_size} bytes, not more than half's ${half_size}")
    math(EXPR failures "${failures} + 1")
endif()

finish()
