cmake_minimum_required(VERSION 3.25)
# Hostile scene files, options and environment maps through `speculum render` (issue 12): each
# must exit 1 within 20 seconds with one message naming the file (and the key), nothing written.
# Run by ctest: cmake -DSPECULUM=... -DSOURCE_DIR=... -DWORK_DIR=... -P hostile_scenes.cmake
include("${CMAKE_CURRENT_LIST_DIR}/common.cmake")

set(good_camera [=["camera": {"position": [0, 1, 4], "target": [0, 0, 0]}]=])
function(scene_with name body)
    write(${name}.json "{${good_camera}, ${body}}")
endfunction()
write(good.json "{${good_camera}, \"objects\": [{\"name\": \"box\", \"shape\": \"box\"}]}")

# ---- Reading the scene file: bounded, and never from something that does not end.
string(REPEAT "[" 100000 open)
string(REPEAT "]" 100000 close)
write(deep.json "{\n  \"objects\": ${open}${close}\n}\n")
expect_error(deep_nesting "deep\\.json.*nested deeper than 256 levels at line 2, column 269" render deep.json)
expect_error(dev_zero "/dev/zero: is a device" render /dev/zero)
execute_process(COMMAND mkfifo "${WORK_DIR}/pipe.json" RESULT_VARIABLE fifo_rc)
if(fifo_rc EQUAL 0)
    expect_error(fifo "pipe\\.json: is a pipe" render pipe.json)
endif()
expect_error(directory "is a directory" render "${WORK_DIR}")
write(malformed.json "{\"objects\": [1,]}")
expect_error(malformed "malformed\\.json: invalid JSON at line 1, column 16" render malformed.json)

# ---- Environment maps: truncated, lying or empty.
set(venice "${SOURCE_DIR}/assets/environments/venice_sunset_1k.hdr")
file(SIZE "${venice}" venice_size)
foreach(permille IN ITEMS 1 100 500 900 990)
    math(EXPR cut "${venice_size} * ${permille} / 1000")
    execute_process(COMMAND head -c ${cut} "${venice}" OUTPUT_FILE "${WORK_DIR}/cut${permille}.hdr")
    scene_with(cut${permille} "\"objects\": [], \"environment\": {\"equirect\": \"cut${permille}.hdr\"}")
    expect_error(truncated_hdr_${permille} "cut${permille}\\.json: environment\\.equirect: .*cut${permille}\\.hdr: truncated"
                 render cut${permille}.json)
endforeach()
write(huge.hdr "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 16384 +X 8192\nabcd")
scene_with(huge_hdr "\"objects\": [], \"environment\": {\"equirect\": \"huge.hdr\"}")
expect_error(huge_hdr "environment\\.equirect: .*huge\\.hdr: is 8192x16384, more than the limit of 64 Mpixel"
             render huge_hdr.json)
write(text_face.txt "not an image")
scene_with(text_face "\"objects\": [], \"environment\": {\"cubemap\": [\"text_face.txt\", \"text_face.txt\", \"text_face.txt\", \"text_face.txt\", \"text_face.txt\", \"text_face.txt\"]}")
expect_error(text_face "environment\\.cubemap\\[0\\]: .*text_face\\.txt: is not a PNG, JPEG, BMP or TGA image"
             render text_face.json)
scene_with(empty_equirect "\"objects\": [], \"environment\": {\"equirect\": \"\"}")
expect_error(empty_equirect "environment\\.equirect: must not be empty" render empty_equirect.json)
scene_with(empty_face "\"objects\": [], \"environment\": {\"cubemap\": [\"\", \"\", \"\", \"\", \"\", \"\"]}")
expect_error(empty_face "environment\\.cubemap\\[0\\]: must not be empty" render empty_face.json)
scene_with(empty_model "\"objects\": [{\"name\": \"m\", \"shape\": \"mesh\", \"model\": \"\"}]")
expect_error(empty_model "objects\\[0\\]\\.model: must not be empty" render empty_model.json)

# ---- Numbers past what float precision, the tone map or the depth buffer can carry.
scene_with(intensity "\"objects\": [], \"lights\": [{\"type\": \"point\", \"position\": [0, 2, 0], \"intensity\": 3e38}]")
expect_error(intensity "intensity\\.json: lights\\[0\\]\\.intensity: must be at most 1000000" render intensity.json)
scene_with(emissive "\"objects\": [{\"name\": \"e\", \"shape\": \"box\", \"material\": {\"emissive\": [1e38, 1e38, 1e38]}}]")
expect_error(emissive "objects\\[0\\]\\.material\\.emissive: color components must be at most 10000" render emissive.json)
write(near.json "{\"camera\": {\"position\": [0, 1, 4], \"target\": [0, 0, 0], \"near\": 1e-30}, \"objects\": []}")
expect_error(near "near\\.json: camera\\.near: must be at least 1e-06" render near.json)
write(depth_range.json "{\"camera\": {\"position\": [0, 1, 4], \"target\": [0, 0, 0], \"near\": 0.0001, \"far\": 10000}, \"objects\": []}")
expect_error(depth_range "camera\\.far: is more than 10000000 times near" render depth_range.json)
write(position.json "{\"camera\": {\"position\": [1e38, 1, 4], \"target\": [0, 0, 0]}, \"objects\": []}")
expect_error(position "camera\\.position: element 0 is out of range" render position.json)
scene_with(translate "\"objects\": [{\"name\": \"b\", \"shape\": \"box\", \"transform\": {\"translate\": [0, 3e38, 0]}}]")
expect_error(translate "objects\\[0\\]\\.transform\\.translate: element 1 is out of range" render translate.json)
scene_with(scale "\"objects\": [{\"name\": \"b\", \"shape\": \"box\", \"transform\": {\"scale\": 1e-30}}]")
expect_error(scale "objects\\[0\\]\\.transform\\.scale: scale components must be from 1e-06 to 1000000 in magnitude" render scale.json)
scene_with(radius "\"objects\": [{\"name\": \"s\", \"shape\": \"sphere\", \"radius\": 1e30}]")
expect_error(radius "objects\\[0\\]\\.radius: the radius must be from 1e-06 to 1000000" render radius.json)
scene_with(degenerate_quad "\"objects\": [{\"name\": \"m\", \"shape\": \"quad\", \"size\": [1e-30, 1e-30], \"mirror\": {}}]")
expect_error(degenerate_quad "objects\\[0\\]\\.size: sizes must be from 1e-06" render degenerate_quad.json)
string(REPEAT "{\"type\": \"directional\", \"direction\": [0, -1, 0]}, " 8 lights)
scene_with(nine_lights "\"objects\": [], \"lights\": [${lights}{\"type\": \"directional\", \"direction\": [0, -1, 0]}]")
expect_error(nine_lights "nine_lights\\.json: lights: has 9 lights; the renderer lights with at most 8" render nine_lights.json)

# ---- --set values: a JSON typo is reported as JSON, not taken as a string.
# (Last, after -o: CMake would join the list elements after an unbalanced "[".)
expect_error(set_json_typo "--set: camera\\.position: \"\\[0,1\" is not valid JSON"
             render good.json -o "${WORK_DIR}/set_json_typo.png" --set "camera.position=[0,1")
expect_error(set_literal_case "--set: render\\.stencil: .*lower case" render good.json --set render.stencil=False)

finish()
