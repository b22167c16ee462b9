# speculum view MODEL builds the same scene around a model file as speculum render MODEL: the
# screenshot of a textured glTF over its floor mirror, and of an OBJ with no floor, match their
# headless renders, and the floor mirror shows in both (the images with and without it differ).
include("${CMAKE_CURRENT_LIST_DIR}/common.cmake")
if(NOT XVFB_RUN)
    return()
endif()
set(models "${SOURCE_DIR}/assets/models")
run_viewer("${models}/BoxTextured.glb" --size 320x180 --screenshot box_view.png --frames 3)
run_render("${models}/BoxTextured.glb" --size 320x180 -o box_render.png)
compare_images(box_view.png box_render.png MAX_MEAN 2 WHY "the viewer's scene around a glTF differs from render's")
run_render("${models}/BoxTextured.glb" --floor none --size 320x180 -o box_no_floor.png)
compare_images(box_view.png box_no_floor.png MIN_MEAN 1 WHY "the viewer's model scene has no floor mirror")
run_viewer("${models}/teapot.obj" --floor none --size 320x180 --screenshot teapot_view.png --frames 3)
run_render("${models}/teapot.obj" --floor none --size 320x180 -o teapot_render.png)
compare_images(teapot_view.png teapot_render.png MAX_MEAN 2 WHY "the viewer's scene around an OBJ differs from render's")
