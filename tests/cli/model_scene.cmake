cmake_minimum_required(VERSION 3.25)
# `speculum render MODEL`: each model the repository ships renders as a scene of its own (a PNG
# of the requested size, differing with and without the floor mirror), and --camera, --floor and
# --scene are refused, before anything is written, where they name nothing or do not apply.
include("${CMAKE_CURRENT_LIST_DIR}/common.cmake")

set(models "${SOURCE_DIR}/assets/models")
foreach(model IN ITEMS Box.glb BoxTextured.glb NegativeScaleTest.glb OrientationTest.glb Suzanne/Suzanne.gltf teapot.obj)
    get_filename_component(stem "${model}" NAME_WE)
    foreach(floor IN ITEMS mirror none)
        execute_process(COMMAND "${SPECULUM}" render "${models}/${model}" --floor ${floor} --size 160x90
                                -o "${WORK_DIR}/${stem}_${floor}.png"
                        RESULT_VARIABLE rc ERROR_VARIABLE err TIMEOUT 120)
        if(NOT rc EQUAL 0)
            message(SEND_ERROR "render ${model} --floor ${floor} failed (${rc}): ${err}")
            math(EXPR failures "${failures} + 1")
            continue()
        endif()
        file(READ "${WORK_DIR}/${stem}_${floor}.png" header LIMIT 24 HEX)
        # PNG signature, then IHDR: width 160 (0xa0), height 90 (0x5a).
        if(NOT header MATCHES "^89504e470d0a1a0a0000000d49484452000000a00000005a")
            message(SEND_ERROR "${model}: not a 160x90 PNG: ${header}")
            math(EXPR failures "${failures} + 1")
        endif()
    endforeach()
    file(SHA256 "${WORK_DIR}/${stem}_mirror.png" with_floor)
    file(SHA256 "${WORK_DIR}/${stem}_none.png" without_floor)
    if(with_floor STREQUAL without_floor)
        message(SEND_ERROR "${model}: the floor mirror changed nothing")
        math(EXPR failures "${failures} + 1")
    endif()
    file(REMOVE "${WORK_DIR}/${stem}_mirror.png" "${WORK_DIR}/${stem}_none.png")
endforeach()

write(scene.json [=[{"objects": []}]=])
expect_error(camera_unknown_name "--camera: .*Box.glb has no camera named \"front\"; the file places no cameras"
             render "${models}/Box.glb" --camera front)
expect_error(camera_unknown_index "--camera: .*Box.glb has no camera 3" render "${models}/Box.glb" --camera 3)
expect_error(camera_on_obj "--camera: .*teapot.obj is an OBJ file, which holds no cameras"
             render "${models}/teapot.obj" --camera 0)
expect_error(floor_unknown "--floor: unknown floor \"wood\"; expected \"mirror\", \"plain\" or \"none\""
             render "${models}/Box.glb" --floor wood)
expect_error(camera_on_scene_file "--camera: applies to a model file .*scene.json is a scene file"
             render scene.json --camera 0)
expect_error(scene_out_of_range "--scene: there is no scene 4: .*Box.glb has 1 scene \\(0\\)"
             render "${models}/Box.glb" --scene 4)
expect_error(scene_on_scene_file "--scene: applies to a glTF model file .*scene.json is a scene file"
             render scene.json --scene 0)
expect_error(floor_without_scene "--floor: applies to a model file .*no scene was given" render --floor none)
expect_error(set_unknown_object "no element named \"lamp\"" render "${models}/Box.glb" --set objects.lamp.size=1)
expect_error(model_missing "nothing.glb: model file not found" render nothing.glb)
finish()
