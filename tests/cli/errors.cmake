cmake_minimum_required(VERSION 3.25)
# Bad input through the command line: each case must exit non-zero, print one clear message
# naming the file or key, and leave no output file behind.
# Run by ctest: cmake -DSPECULUM=... -DSOURCE_DIR=... -DWORK_DIR=... -P errors.cmake
include("${CMAKE_CURRENT_LIST_DIR}/common.cmake")

set(good_camera [=["camera": {"position": [0, 1, 4], "target": [0, 0, 0]}]=])
write(malformed.json "{\n  \"objects\": [\n    {\"name\": \"a\", \"shape\": \"box\",,}\n  ]\n}\n")
write(unknown_key.json "{${good_camera}, \"objects\": [], \"rendr\": {}}")
write(wrong_type.json "{${good_camera}, \"objects\": [{\"name\": \"b\", \"shape\": \"sphere\", \"radius\": \"big\"}]}")
write(missing_model.json "{${good_camera}, \"objects\": [{\"name\": \"m\", \"shape\": \"mesh\", \"model\": \"nowhere/gone.glb\"}]}")
write(nonplanar.json "{${good_camera}, \"objects\": [{\"name\": \"ball\", \"shape\": \"sphere\", \"mirror\": {}}]}")
write(zero_up.json "{\"camera\": {\"position\": [0, 1, 4], \"target\": [0, 0, 0], \"up\": [0, 0, 0]}, \"objects\": []}")
write(zero_size.json "{${good_camera}, \"objects\": [{\"name\": \"flat\", \"shape\": \"box\", \"size\": [1, 0, 1]}]}")
write(zero_scale.json "{${good_camera}, \"objects\": [{\"name\": \"gone\", \"shape\": \"box\", \"transform\": {\"scale\": [1, 0, 1]}}]}")
write(missing_face.json "{${good_camera}, \"objects\": [], \"environment\": {\"cubemap\": [\"a.png\", \"b.png\", \"c.png\", \"d.png\", \"e.png\", \"f.png\"]}}")
write(not_hdr.json "{${good_camera}, \"objects\": [], \"environment\": {\"equirect\": \"malformed.json\"}}")
write(probe_zero.json "{${good_camera}, \"objects\": [{\"name\": \"p\", \"shape\": \"sphere\", \"probe\": {\"resolution\": 0}}]}")
write(probe_huge.json "{${good_camera}, \"objects\": [{\"name\": \"p\", \"shape\": \"sphere\", \"probe\": {\"resolution\": 100000}}]}")
write(probe_box.json "{${good_camera}, \"objects\": [{\"name\": \"p\", \"shape\": \"sphere\", \"transform\": {\"translate\": [5, 0, 0]}, \"probe\": {\"box_projection\": {\"min\": [-1, -1, -1], \"max\": [1, 1, 1]}}}]}")
write(good.json "{${good_camera}, \"objects\": [{\"name\": \"box\", \"shape\": \"box\"}]}")

expect_error(malformed "malformed\\.json.*line 3" render malformed.json)
expect_error(unknown_key "unknown_key\\.json.*rendr" render unknown_key.json)
expect_error(wrong_type "wrong_type\\.json.*objects\\[0\\]\\.radius" render wrong_type.json)
expect_error(missing_scene "does_not_exist\\.json" render does_not_exist.json)
expect_error(missing_model "gone\\.glb" render missing_model.json)
expect_error(nonplanar "nonplanar\\.json.*objects\\[0\\]\\.mirror.*planar" render nonplanar.json)
expect_error(zero_up "zero_up\\.json.*camera\\.up" render zero_up.json)
expect_error(zero_size "zero_size\\.json.*objects\\[0\\]\\.size" render zero_size.json)
expect_error(zero_scale "zero_scale\\.json.*objects\\[0\\]\\.transform\\.scale" render zero_scale.json)
expect_error(size_zero "--size.*0x0" render good.json --size 0x0)
expect_error(size_huge "--size.*100000x100000.*too large" render good.json --size 100000x100000)
expect_error(size_garbage "--size.*expected WIDTHxHEIGHT" render good.json --size big)
expect_error(bad_set_value "render\\.max_depth" render good.json --set render.max_depth=-1)
expect_error(bad_set_syntax "--set.*=" render good.json --set render.stencil)
expect_error(bad_set_key "render\\.stencl" render good.json --set render.stencl=false)
expect_error(unwritable "cannot write|does not exist" render good.json --size 8x8 -o "${WORK_DIR}/no/such/dir/x.png")

expect_error(missing_face "missing_face\\.json.*environment\\.cubemap\\[0\\].*a\\.png" render missing_face.json)
expect_error(not_hdr "not_hdr\\.json.*environment\\.equirect.*not a Radiance HDR" render not_hdr.json)
expect_error(probe_zero "probe_zero\\.json.*objects\\[0\\]\\.probe\\.resolution" render probe_zero.json)
expect_error(probe_huge "probe_huge\\.json.*objects\\[0\\]\\.probe\\.resolution" render probe_huge.json)
expect_error(probe_box "probe_box\\.json.*box_projection.*does not contain" render probe_box.json)
expect_error(frames_pattern "-o.*frame number" render good.json --frames 3 -o "${WORK_DIR}/seq.png")

# No GL driver: glvnd finds no EGL vendor, and the message says what to install.
execute_process(COMMAND "${CMAKE_COMMAND}" -E env __EGL_VENDOR_LIBRARY_FILENAMES=/nonexistent/vendor.json
                        "${SPECULUM}" render good.json -o "${WORK_DIR}/no_driver.png"
                RESULT_VARIABLE rc ERROR_VARIABLE stderr WORKING_DIRECTORY "${WORK_DIR}" TIMEOUT 60)
if(rc EQUAL 0 OR NOT stderr MATCHES "no EGL driver.*install Mesa" OR EXISTS "${WORK_DIR}/no_driver.png")
    message(SEND_ERROR "no_driver: expected a clear failure, got ${rc}: ${stderr}")
    math(EXPR failures "${failures} + 1")
else()
    message(STATUS "ok: no_driver: ${stderr}")
endif()

finish()
