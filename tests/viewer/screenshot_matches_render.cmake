# speculum view --screenshot of the default scene matches speculum render of it: the viewer
# renders through the same library, into a window instead of an EGL surface.
include("${CMAKE_CURRENT_LIST_DIR}/common.cmake")
if(NOT XVFB_RUN)
    return()
endif()
run_viewer(--size 640x360 --screenshot view.png --frames 3)
run_render(--size 640x360 -o render.png)
compare_images(view.png render.png MAX_MEAN 2 WHY "the viewer's screenshot differs from the headless render")
