# Helpers of the viewer tests (cmake -P scripts): the viewer under a virtual X display, headless
# renders, image comparison. Each script gets SPECULUM, IMAGE_DIFF, SOURCE_DIR and WORK_DIR.
cmake_minimum_required(VERSION 3.25)

# Skips the test (ctest's SKIP_REGULAR_EXPRESSION matches "SKIPPED:") where no virtual display
# can run: CI installs xvfb with scripts/install-deps.sh.
find_program(XVFB_RUN xvfb-run)
if(NOT XVFB_RUN)
    message(STATUS "SKIPPED: xvfb-run not found; install xvfb (scripts/install-deps.sh) to run the viewer tests")
    return()
endif()

file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")

# speculum view ARGS... under xvfb-run, with llvmpipe; fails the test when it does not exit 0.
function(run_viewer)
    execute_process(COMMAND "${XVFB_RUN}" -a -s "-screen 0 1280x1024x24" "${SPECULUM}" view --no-vsync ${ARGN}
                    WORKING_DIRECTORY "${WORK_DIR}" RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err
                    TIMEOUT 300)
    message(STATUS "speculum view ${ARGN}:\n${out}${err}")
    if(NOT rc EQUAL 0)
        message(FATAL_ERROR "speculum view ${ARGN} failed (${rc})")
    endif()
    set(VIEWER_OUTPUT "${out}" PARENT_SCOPE)
endfunction()

# speculum render ARGS... headless.
function(run_render)
    execute_process(COMMAND "${SPECULUM}" render ${ARGN} WORKING_DIRECTORY "${WORK_DIR}"
                    RESULT_VARIABLE rc ERROR_VARIABLE err TIMEOUT 300)
    if(NOT rc EQUAL 0)
        message(FATAL_ERROR "speculum render ${ARGN} failed (${rc}): ${err}")
    endif()
endfunction()

# Fails unless the mean absolute difference per channel of A and B is within [MIN, MAX].
function(compare_images a b)
    cmake_parse_arguments(ARG "" "MAX_MEAN;MIN_MEAN;WHY" "" ${ARGN})
    set(bounds)
    if(DEFINED ARG_MAX_MEAN)
        list(APPEND bounds --max-mean ${ARG_MAX_MEAN})
    endif()
    if(DEFINED ARG_MIN_MEAN)
        list(APPEND bounds --min-mean ${ARG_MIN_MEAN})
    endif()
    execute_process(COMMAND "${IMAGE_DIFF}" "${a}" "${b}" ${bounds} WORKING_DIRECTORY "${WORK_DIR}"
                    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
    message(STATUS "${a} vs ${b}: ${out}")
    if(NOT rc EQUAL 0)
        message(FATAL_ERROR "${ARG_WHY}: ${a} vs ${b}: ${out}${err}")
    endif()
endfunction()

# The "camera" of a JSON file written by the script's camera-json, as --set overrides.
function(camera_overrides file out_var)
    file(READ "${WORK_DIR}/${file}" json)
    string(JSON position GET "${json}" camera position)
    string(JSON target GET "${json}" camera target)
    string(JSON up GET "${json}" camera up)
    string(REGEX REPLACE "[ \n]" "" position "${position}")
    string(REGEX REPLACE "[ \n]" "" target "${target}")
    string(REGEX REPLACE "[ \n]" "" up "${up}")
    set(${out_var} --set camera.position=${position} --set camera.target=${target} --set camera.up=${up} PARENT_SCOPE)
endfunction()
