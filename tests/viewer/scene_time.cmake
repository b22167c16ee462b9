# Scene time in the viewer: `time 1` poses the scene as `speculum render --fps 1` does its frame
# 1, and a scripted or --screenshot run stays at time 0 however many frames pass (deterministic).
include("${CMAKE_CURRENT_LIST_DIR}/common.cmake")
if(NOT XVFB_RUN)
    return()
endif()
# A cube orbiting the chrome ball at 60°/s, spinning, seen close up; the probe follows it.
set(scene "${SOURCE_DIR}/scenes/probe_room.json" --set "camera.position=[0.9, 1.3, 1.6]"
    --set "camera.target=[-0.7, 0.7, -0.4]" --set camera.fov_y=35)
file(WRITE "${WORK_DIR}/script.txt" "
frames 30
screenshot at-0.png
time 1
frames 3
screenshot at-1.png
")
run_viewer("${scene}" --size 480x270 --script script.txt)
run_viewer("${scene}" --size 480x270 --screenshot shot.png --frames 30)
run_render("${scene}" --size 480x270 --frames 2 --fps 1 -o render-%d.png)
compare_images(at-0.png render-0.png MAX_MEAN 2 WHY "scripted frames moved scene time")
compare_images(shot.png render-0.png MAX_MEAN 2 WHY "--frames moved scene time in a --screenshot run")
compare_images(at-1.png render-1.png MAX_MEAN 2 WHY "time 1 differs from the headless frame at 1 s")
compare_images(at-1.png render-0.png MIN_MEAN 0.3 WHY "time 1 shows the scene as at time 0")
