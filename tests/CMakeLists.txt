find_package(GTest CONFIG REQUIRED)
include(GoogleTest)

# No GL: math, views, scene parsing. Always run.
add_executable(speculum_unit_tests
    unit/reflection_test.cpp
    unit/projection_test.cpp
    unit/view_test.cpp
    unit/shadow_caster_test.cpp
    unit/mesh_order_test.cpp
    unit/frame_plan_test.cpp
    unit/shapes_test.cpp
    unit/scene_loader_test.cpp
    unit/schema_test.cpp
    unit/environment_loader_test.cpp
    unit/probe_levels_test.cpp
    unit/prefilter_samples_test.cpp
    unit/debug_view_test.cpp
    unit/model_import_hardening_test.cpp
    unit/strict_json_test.cpp
    unit/scene_limits_test.cpp
    unit/metrics_test.cpp
    unit/assert_test.cpp
    unit/trace_test.cpp
    unit/normal_map_test.cpp
    unit/model_scene_test.cpp)
target_compile_definitions(speculum_unit_tests PRIVATE SPECULUM_ASSET_DIR="${PROJECT_SOURCE_DIR}/assets")
# The ci presets promise assertions: there, a build with NDEBUG fails Build.AssertionsAreOn.
if(SPECULUM_REQUIRE_ASSERTIONS)
    target_compile_definitions(speculum_unit_tests PRIVATE SPECULUM_REQUIRE_ASSERTIONS)
endif()
target_link_libraries(speculum_unit_tests PRIVATE speculum::speculum GTest::gtest_main nlohmann_json::nlohmann_json PkgConfig::STB)
target_include_directories(speculum_unit_tests PRIVATE ${PROJECT_SOURCE_DIR}/src)
gtest_discover_tests(speculum_unit_tests DISCOVERY_TIMEOUT 60)

# Real renders through one headless EGL context (llvmpipe in CI).
add_executable(speculum_render_tests
    render/render_fixture.cpp
    render/planar_mirror_test.cpp
    render/model_test.cpp
    render/environment_test.cpp
    render/cube_maps_test.cpp
    render/debug_view_test.cpp
    render/gl_debug_test.cpp
    render/renderer_api_test.cpp
    render/ground_truth_test.cpp
    render/texture_mirror_test.cpp
    render/normal_map_test.cpp
    render/shadow_test.cpp
    render/spot_light_test.cpp
    render/model_scene_test.cpp
    render/material_test.cpp
    render/ssr_test.cpp
    render/cluster_culling_test.cpp)
target_link_libraries(speculum_render_tests PRIVATE speculum::speculum GTest::gtest PkgConfig::EPOXY nlohmann_json::nlohmann_json)
target_include_directories(speculum_render_tests PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_compile_definitions(speculum_render_tests PRIVATE SPECULUM_ASSET_DIR="${PROJECT_SOURCE_DIR}/assets")
# Mesa unloads its driver at exit, so LeakSanitizer cannot attribute (or suppress) the driver's
# own allocations: leak checking stays on for the tests that do not load a GL driver.
set(GL_TEST_ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0")
gtest_discover_tests(speculum_render_tests DISCOVERY_TIMEOUT 60
                     PROPERTIES LABELS render ENVIRONMENT "${GL_TEST_ENVIRONMENT}")

# The command line, end to end: exit codes, messages, no half-written output.
add_test(NAME cli.errors COMMAND ${CMAKE_COMMAND} -DSPECULUM=$<TARGET_FILE:speculum_cli>
         -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/cli-errors
         -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/errors.cmake)
set_tests_properties(cli.errors PROPERTIES ENVIRONMENT "${GL_TEST_ENVIRONMENT}")
# Hostile input and output paths: each case file includes cli/common.cmake.
foreach(name IN ITEMS hostile_models hostile_scenes output trace compare model_scene)
    add_test(NAME cli.${name} COMMAND ${CMAKE_COMMAND} -DSPECULUM=$<TARGET_FILE:speculum_cli>
             -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/cli-${name}
             -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/${name}.cmake)
    set_tests_properties(cli.${name} PROPERTIES ENVIRONMENT "${GL_TEST_ENVIRONMENT}" LABELS cli)
endforeach()
add_test(NAME cli.render_default COMMAND ${CMAKE_COMMAND} -DSPECULUM=$<TARGET_FILE:speculum_cli>
         -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/cli-render -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/render_default.cmake)
set_tests_properties(cli.render_default PROPERTIES ENVIRONMENT "${GL_TEST_ENVIRONMENT}")

# The code's structure: the renderer calls GL only through src/gl's wrappers.
add_test(NAME structure.no_raw_gl_in_render COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
         -P ${CMAKE_CURRENT_SOURCE_DIR}/structure/no_raw_gl.cmake)

# A short soak: every frame of an animated scene with probes and nested mirrors leaves the live
# GL objects and the heap where the first frames put them (benchmarks/soak.cpp; 10,000 frames
# there, 500 here: 2 MiB between the halves' medians is a leak of 8 KiB a frame, beyond the
# 1 MiB steps llvmpipe's heap takes by itself).
if(SPECULUM_BUILD_BENCHMARKS)
    add_test(NAME soak.short COMMAND speculum_soak --frames 500 --every 25 --size 96x54 --max-heap-growth-mib 2)
    set_tests_properties(soak.short PROPERTIES
                         ENVIRONMENT "${GL_TEST_ENVIRONMENT};GLIBC_TUNABLES=glibc.malloc.trim_threshold=1073741824"
                         LABELS "render;soak")
endif()

# ---- viewer (speculum view): begin ----------------------------------------------------------
# The viewer's GL-free half (camera math, controls, settings, scripts) as unit tests, and the
# viewer itself end to end under a virtual X display (xvfb-run, llvmpipe). Where xvfb-run is
# missing the end-to-end tests report "SKIPPED:" and ctest counts them as skipped.
if(SPECULUM_BUILD_VIEWER AND TARGET speculum_viewer_core)
    add_executable(speculum_viewer_unit_tests viewer/camera_controller_test.cpp unit/viewer_probe_settings_test.cpp
                   unit/viewer_mirror_settings_test.cpp)
    target_link_libraries(speculum_viewer_unit_tests PRIVATE speculum_viewer_core GTest::gtest_main)
    gtest_discover_tests(speculum_viewer_unit_tests DISCOVERY_TIMEOUT 60 TEST_PREFIX viewer.unit.)

    add_executable(speculum_image_diff viewer/image_diff.cpp)
    target_link_libraries(speculum_image_diff PRIVATE speculum::speculum)

    set(VIEWER_TEST_ENVIRONMENT "${GL_TEST_ENVIRONMENT};LIBGL_ALWAYS_SOFTWARE=1")
    foreach(name IN ITEMS screenshot_matches_render behind_mirror scene_time model_matches_render)
        add_test(NAME viewer.${name} COMMAND ${CMAKE_COMMAND}
                 -DSPECULUM=$<TARGET_FILE:speculum_cli> -DIMAGE_DIFF=$<TARGET_FILE:speculum_image_diff>
                 -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/viewer-${name}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/viewer/${name}.cmake)
    endforeach()
    add_test(NAME viewer.reload COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/viewer/reload_test.sh
             $<TARGET_FILE:speculum_cli> $<TARGET_FILE:speculum_image_diff> ${PROJECT_SOURCE_DIR}
             ${CMAKE_CURRENT_BINARY_DIR}/viewer-reload)
    set_tests_properties(viewer.screenshot_matches_render viewer.behind_mirror viewer.scene_time viewer.model_matches_render
                         viewer.reload PROPERTIES
                         ENVIRONMENT "${VIEWER_TEST_ENVIRONMENT}" SKIP_REGULAR_EXPRESSION "SKIPPED:"
                         LABELS "viewer;render" TIMEOUT 600)
    add_test(NAME viewer.no_display COMMAND ${CMAKE_COMMAND} -DSPECULUM=$<TARGET_FILE:speculum_cli>
             -P ${CMAKE_CURRENT_SOURCE_DIR}/viewer/no_display.cmake)
    set_tests_properties(viewer.no_display PROPERTIES ENVIRONMENT "${GL_TEST_ENVIRONMENT}" LABELS viewer)
endif()
# ---- viewer (speculum view): end ------------------------------------------------------------
