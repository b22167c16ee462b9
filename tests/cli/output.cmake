cmake_minimum_required(VERSION 3.25)
# Where -o points: devices and FIFOs are written in place and never replaced, symbolic links are
# written through, the format follows the extension, and every refusal happens before any file
# is touched. Options: exit code 1 for every bad option, --version.
include("${CMAKE_CURRENT_LIST_DIR}/common.cmake")

write(good.json [=[{"camera": {"position": [0, 1, 4], "target": [0, 0, 0]},
  "objects": [{"name": "box", "shape": "box"}]}]=])
write(probe.json [=[{"camera": {"position": [0, 1, 4], "target": [0, 0, 0]},
  "objects": [{"name": "ball", "shape": "sphere", "probe": {"resolution": 8}}]}]=])

# run_ok(<case> <args...>): exit 0 within 60 s; sets <case>_stderr / <case>_stdout.
function(run_ok name)
    execute_process(COMMAND "${SPECULUM}" ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err
                    WORKING_DIRECTORY "${WORK_DIR}" TIMEOUT 60)
    if(NOT rc EQUAL 0)
        message(SEND_ERROR "${name}: expected success, got '${rc}': ${err}")
        math(EXPR f "${failures} + 1")
        set(failures ${f} PARENT_SCOPE)
    else()
        message(STATUS "ok: ${name}: ${err}")
    endif()
    set(${name}_stderr "${err}" PARENT_SCOPE)
    set(${name}_stdout "${out}" PARENT_SCOPE)
endfunction()

function(check name condition_text)
    if(${ARGN})
        message(STATUS "ok: ${name}")
    else()
        message(SEND_ERROR "${name}: expected ${condition_text}")
        math(EXPR f "${failures} + 1")
        set(failures ${f} PARENT_SCOPE)
    endif()
endfunction()

# A file's first bytes as hex, to tell PNG (89504e47) from JPEG (ffd8ff).
function(magic file var)
    file(READ "${file}" bytes LIMIT 4 HEX)
    set(${var} "${bytes}" PARENT_SCOPE)
endfunction()

# Character devices: written to, still devices afterwards.
run_ok(dev_null render good.json --size 16x16 -o /dev/null)
execute_process(COMMAND stat -c %F /dev/null OUTPUT_VARIABLE kind OUTPUT_STRIP_TRAILING_WHITESPACE)
check(dev_null_intact "/dev/null to stay a character device, it is '${kind}'" kind STREQUAL "character special file")
expect_error(dev_full "/dev/full.*No space left on device" render good.json --size 16x16 -o /dev/full)
execute_process(COMMAND stat -c %F /dev/full OUTPUT_VARIABLE kind OUTPUT_STRIP_TRAILING_WHITESPACE)
check(dev_full_intact "/dev/full to stay a character device, it is '${kind}'" kind STREQUAL "character special file")
execute_process(COMMAND "${SPECULUM}" render good.json --size 16x16 -o /dev/stdout
                OUTPUT_FILE "${WORK_DIR}/stdout.bin" RESULT_VARIABLE rc WORKING_DIRECTORY "${WORK_DIR}" TIMEOUT 60)
magic("${WORK_DIR}/stdout.bin" bytes)
check(dev_stdout "a PNG on standard output, got exit ${rc} and bytes ${bytes}" rc EQUAL 0 AND bytes STREQUAL "89504e47")
file(REMOVE "${WORK_DIR}/stdout.bin")

# A symbolic link is written through: the link stays, its target becomes the image.
file(WRITE "${WORK_DIR}/target.data" "old contents")
file(CREATE_LINK target.data "${WORK_DIR}/link.png" SYMBOLIC)
run_ok(symlink render good.json --size 16x16 -o link.png)
magic("${WORK_DIR}/target.data" bytes)
check(symlink_written_through "link.png to stay a link and target.data to hold a PNG (${bytes})"
      IS_SYMLINK "${WORK_DIR}/link.png" AND bytes STREQUAL "89504e47")
# A dangling link creates the file it names.
file(CREATE_LINK made.data "${WORK_DIR}/dangling.png" SYMBOLIC)
run_ok(dangling_symlink render good.json --size 16x16 -o dangling.png)
magic("${WORK_DIR}/made.data" bytes)
check(dangling_symlink_target "made.data to be created as a PNG (${bytes})" IS_SYMLINK "${WORK_DIR}/dangling.png" AND bytes STREQUAL "89504e47")
file(REMOVE "${WORK_DIR}/link.png" "${WORK_DIR}/dangling.png" "${WORK_DIR}/target.data" "${WORK_DIR}/made.data")
# A link loop is refused.
file(CREATE_LINK loop_b.png "${WORK_DIR}/loop_a.png" SYMBOLIC)
file(CREATE_LINK loop_a.png "${WORK_DIR}/loop_b.png" SYMBOLIC)
expect_error(symlink_loop "loop_a\\.png.*symbolic links" render good.json --size 16x16 -o loop_a.png)
file(REMOVE "${WORK_DIR}/loop_a.png" "${WORK_DIR}/loop_b.png")

# The format follows the extension.
run_ok(jpeg render good.json --size 16x16 -o out.JPG)
magic("${WORK_DIR}/out.JPG" bytes)
check(jpeg_format "out.JPG to be a JPEG (${bytes})" bytes MATCHES "^ffd8ff")
file(REMOVE "${WORK_DIR}/out.JPG")
expect_error(exr_refused "out\\.exr.*unsupported image format '\\.exr'.*\\.png" render good.json --size 16x16 -o out.exr)
expect_error(no_extension "out.*no extension" render good.json --size 16x16 -o out)
expect_error(empty_output "(-o|--output)" render good.json -o "")
expect_error(directory_output "is a directory" render good.json --size 16x16 -o "${WORK_DIR}")
expect_error(missing_directory "does not exist" render good.json --size 16x16 -o "${WORK_DIR}/none/x.png")
execute_process(COMMAND mkfifo "${WORK_DIR}/pipe")
expect_error(fifo_without_reader "pipe: is a FIFO that no process is reading" render good.json --size 16x16 -o "${WORK_DIR}/pipe")
file(REMOVE "${WORK_DIR}/pipe")
expect_error(frame_pattern_format "out_0000\\.tga.*unsupported" render good.json --frames 2 --size 16x16 -o out_%04d.tga)

# A file where the probe directory should be fails before the image is written.
file(WRITE "${WORK_DIR}/probes_here" "")
expect_error(dump_probes_onto_file "--dump-probes.*probes_here.*not a directory"
             render probe.json --size 16x16 --dump-probes probes_here)
file(REMOVE "${WORK_DIR}/probes_here")

# A size the driver cannot hold is refused with a reason, not a framebuffer status code.
expect_error(size_too_big_for_driver "16384x16384.*(smaller --size|limit)" render good.json --size 16384x16384)

# Bad options: exit code 1 and one line, like every other error; --version.
expect_error(unknown_option "--frobnicate" render good.json --frobnicate)
expect_error(option_not_a_number "--frames" render good.json --frames many)
expect_error(no_command "subcommand" )
expect_error(negative_warmup "--warmup.*-1" bench good.json --warmup -1)
expect_error(zero_bench_frames "--frames" bench good.json --frames 0)
run_ok(version --version)
check(version_text "'speculum <version>' on stdout, got '${version_stdout}'" version_stdout MATCHES "^speculum [0-9]+\\.[0-9]+\\.[0-9]+")

finish()
