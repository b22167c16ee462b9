cmake_minimum_required(VERSION 3.25)
# speculum compare end to end: every bad option is refused before any work with one message
# naming it and nothing written (the output directory not even created); one tiny run writes
# every file, and report.json holds the documented shape.
include("${CMAKE_CURRENT_LIST_DIR}/common.cmake")

set(scene "${SOURCE_DIR}/scenes/small_mirror.json")
set(out "${WORK_DIR}/out")

# expect_refused(<case> <regex> <args...>): expect_error, and the output directory not created.
function(expect_refused name pattern)
    expect_error(${name} "${pattern}" compare "${scene}" -o "${out}" ${ARGN})
    if(EXISTS "${out}")
        message(SEND_ERROR "${name}: created ${out} although the command was refused")
        file(REMOVE_RECURSE "${out}")
        math(EXPR failures "${failures} + 1")
    endif()
    set(failures ${failures} PARENT_SCOPE)
endfunction()

expect_refused(spp_zero "--spp: expected 1 to" --spp 0)
expect_refused(spp_huge "--spp: expected 1 to" --spp 100000000)
expect_refused(frames_zero "--frames: expected 1 to" --frames 0)
expect_refused(size_zero "--size: .*0x0" --size 0x0)
expect_refused(size_garbage "--size: expected WIDTHxHEIGHT" --size big)
expect_refused(unknown_key "--variant: x: .*render\\.stencl: unknown key" --variant x:render.stencl=false)
expect_refused(unknown_key_after_good "--variant: y: .*camera\\.fov: unknown key"
               --variant x:render.stencil=false --variant y:camera.fov=40)
expect_refused(bad_value "--variant: x: .*render\\.stencil" --variant x:render.stencil=3)
expect_refused(no_name "--variant: ':render\\.stencil=false' has no name" --variant :render.stencil=false)
expect_refused(no_colon "--variant: expected NAME:KEY=VALUE.*got 'render\\.stencil=false'"
               --variant render.stencil=false)
expect_refused(no_setting "--variant: 'x:render\\.stencil': expected KEY=VALUE" --variant x:render.stencil)
expect_refused(reserved_name "--variant: the name 'scene' is the scene as given" --variant scene:render.stencil=false)
expect_refused(bad_name "--variant: the name 'a/b' may hold only" --variant a/b:render.stencil=false)
expect_refused(unknown_set "render\\.stencl" --set render.stencl=false)
expect_refused(seed_negative "--seed: expected a seed of 0 or more" --seed -1)
expect_error(output_empty "(-o|--output)" compare "${scene}" -o "")

# -o naming a regular file, or a path below one: refused, the file untouched.
file(WRITE "${WORK_DIR}/plain.txt" "keep me")
expect_error(output_is_file "-o: .*plain\\.txt exists and is not a directory" compare "${scene}" -o "${WORK_DIR}/plain.txt")
expect_error(output_below_file "-o: cannot create .*plain\\.txt is not a directory" compare "${scene}"
             -o "${WORK_DIR}/plain.txt/sub")
file(READ "${WORK_DIR}/plain.txt" kept)
if(NOT kept STREQUAL "keep me")
    message(SEND_ERROR "output_is_file: plain.txt was changed to '${kept}'")
    math(EXPR failures "${failures} + 1")
endif()
file(REMOVE "${WORK_DIR}/plain.txt")

# One tiny run: the scene, a variant with two keys given by repeating its name (a JSON value
# with commas), and a second variant.
execute_process(COMMAND "${SPECULUM}" compare "${scene}" --size 48x27 --spp 1 --frames 1 -o "${out}"
                        --variant off:render.stencil=false --variant off:camera.position=[0,1.5,4]
                        --variant noclip:render.clip_plane=false
                RESULT_VARIABLE rc OUTPUT_VARIABLE stdout ERROR_VARIABLE stderr
                WORKING_DIRECTORY "${WORK_DIR}" TIMEOUT 120)
function(check name)
    if(NOT (${ARGN}))
        message(SEND_ERROR "run: expected ${name}")
        math(EXPR f "${failures} + 1")
        set(failures ${f} PARENT_SCOPE)
    endif()
endfunction()
check("exit code 0, got '${rc}': ${stderr}" rc EQUAL 0)
foreach(name IN ITEMS reference.png compare.png report.json raster-scene.png error-scene.png raster-off.png
                      error-off.png raster-noclip.png error-noclip.png)
    check("${name} to be written" EXISTS "${out}/${name}")
endforeach()
check("the last line of stderr to name the directory: ${stderr}" stderr MATCHES "wrote [^\n]*out[^\n]*\n?$")
check("a Markdown row per variant on stdout: ${stdout}"
      stdout MATCHES "\\| scene \\|" AND stdout MATCHES "\\| off \\|" AND stdout MATCHES "\\| noclip \\|")

if(EXISTS "${out}/report.json")
    file(READ "${out}/report.json" report)
    # string(JSON) fails the script on a missing key: each GET checks the key exists.
    string(JSON spp GET "${report}" reference spp)
    string(JSON seconds_type TYPE "${report}" reference seconds)
    string(JSON width GET "${report}" reference width)
    string(JSON height GET "${report}" reference height)
    string(JSON rays GET "${report}" reference rays)
    check("reference.spp 1, got ${spp}" spp EQUAL 1)
    check("reference.seconds a number, got ${seconds_type}" seconds_type STREQUAL "NUMBER")
    check("reference 48x27, got ${width}x${height}" width EQUAL 48 AND height EQUAL 27)
    check("reference.rays at least one a pixel, got ${rays}" rays GREATER_EQUAL 1296)
    string(JSON count LENGTH "${report}" variants)
    check("3 variants, got ${count}" count EQUAL 3)
    set(names "")
    foreach(i RANGE 2)
        string(JSON name GET "${report}" variants ${i} name)
        list(APPEND names "${name}")
        string(JSON frame_type TYPE "${report}" variants ${i} frame_ms)
        check("variants[${i}].frame_ms a number, got ${frame_type}" frame_type STREQUAL "NUMBER")
        foreach(part IN ITEMS image reflection)
            string(JSON pixels GET "${report}" variants ${i} ${part} pixels)
            foreach(key IN ITEMS psnr ssim delta_e_mean delta_e_p99 over_jnd)
                string(JSON type TYPE "${report}" variants ${i} ${part} ${key})
                # null only for an infinite PSNR (identical pixels) or an empty mask.
                check("variants[${i}].${part}.${key} a number or null, got ${type}"
                      type STREQUAL "NUMBER" OR type STREQUAL "NULL")
                if(pixels GREATER 0 AND NOT key STREQUAL "psnr")
                    check("variants[${i}].${part}.${key} a number over ${pixels} pixels, got ${type}" type STREQUAL "NUMBER")
                endif()
            endforeach()
        endforeach()
        string(JSON image_pixels GET "${report}" variants ${i} image pixels)
        check("variants[${i}].image.pixels 48 * 27, got ${image_pixels}" image_pixels EQUAL 1296)
        string(JSON over GET "${report}" variants ${i} image over_jnd)
        check("variants[${i}].image.over_jnd a fraction, got ${over}" over GREATER_EQUAL 0 AND over LESS_EQUAL 1)
    endforeach()
    list(JOIN names "," names)
    check("variants scene, off, noclip in order, got '${names}'" names STREQUAL "scene,off,noclip")
    string(JSON sets0 LENGTH "${report}" variants 0 sets)
    string(JSON sets1 LENGTH "${report}" variants 1 sets)
    string(JSON set10 GET "${report}" variants 1 sets 0)
    string(JSON set11 GET "${report}" variants 1 sets 1)
    check("scene without sets, got ${sets0}" sets0 EQUAL 0)
    # The mirror is in view: the reflection mask holds some pixels, not all.
    string(JSON mask_pixels GET "${report}" variants 0 reflection pixels)
    check("a reflection mask of some of the 1296 pixels, got ${mask_pixels}" mask_pixels GREATER 0 AND mask_pixels LESS 1296)
    check("off with both keys in order, got ${sets1}: ${set10} ${set11}"
          sets1 EQUAL 2 AND set10 STREQUAL "render.stencil=false" AND set11 STREQUAL "camera.position=[0,1.5,4]")
endif()

finish()
