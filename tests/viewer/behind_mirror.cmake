# Scripted input: orbiting behind a one-sided mirror turns its reflection off (the image equals a
# headless render from the same camera with reflections off, and differs from the two-sided
# mirror's), and `set render.stencil false`, the panel's path, changes the image as the headless
# --set render.stencil=false does.
include("${CMAKE_CURRENT_LIST_DIR}/common.cmake")
if(NOT XVFB_RUN)
    return()
endif()
# A one-sided mirror standing in the open, objects on both sides, background around it.
set(scene "${SOURCE_DIR}/tests/viewer/scenes/open_mirror.json")
set(one_sided --set objects.mirror.mirror.two_sided=false)
set(two_sided --set objects.mirror.mirror.two_sided=true)
file(WRITE "${WORK_DIR}/script.txt" "
frames 2
screenshot front.png
set render.stencil false
frames 1
screenshot front-stencil-off.png
set render.stencil true
# Half a turn about the target (pi / 0.005 rad per pixel): behind the mirror.
orbit 628.3185 0
frames 2
screenshot behind.png
camera-json behind-camera.json
")
run_viewer("${scene}" ${one_sided} --size 480x270 --script script.txt)

# From the front: the reflection is there, and the stencil switch behaves as headless.
run_render("${scene}" ${one_sided} --size 480x270 -o render-front.png)
compare_images(front.png render-front.png MAX_MEAN 2 WHY "the front view differs from the headless render")
run_render("${scene}" ${one_sided} --set render.stencil=false --size 480x270 -o render-front-stencil-off.png)
compare_images(front-stencil-off.png render-front-stencil-off.png MAX_MEAN 2
               WHY "set render.stencil false differs from the headless --set render.stencil=false")
compare_images(front-stencil-off.png front.png MIN_MEAN 0.3 WHY "turning the stencil off changed nothing")

# From behind: the one-sided mirror shows its base material, as with reflections off...
camera_overrides(behind-camera.json camera)
run_render("${scene}" ${one_sided} ${camera} --set render.reflections=false --size 480x270 -o render-behind-off.png)
compare_images(behind.png render-behind-off.png MAX_MEAN 2 WHY "the one-sided mirror still reflects from behind")
# ...where a two-sided mirror reflects: the camera really is behind a working mirror.
run_render("${scene}" ${two_sided} ${camera} --size 480x270 -o render-behind-two-sided.png)
compare_images(behind.png render-behind-two-sided.png MIN_MEAN 0.3
               WHY "from this camera a two-sided mirror shows nothing more: not behind the mirror")
