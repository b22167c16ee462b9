# libspeculum: math and scene (no GL), GL wrappers, the renderer and the headless platform.

set(SHADER_FILES
    ${CMAKE_CURRENT_SOURCE_DIR}/shaders/common.glsl
    ${CMAKE_CURRENT_SOURCE_DIR}/shaders/mesh.vert
    ${CMAKE_CURRENT_SOURCE_DIR}/shaders/mesh.frag
    ${CMAKE_CURRENT_SOURCE_DIR}/shaders/depth.frag
    ${CMAKE_CURRENT_SOURCE_DIR}/shaders/mesh_layered.geom
    ${CMAKE_CURRENT_SOURCE_DIR}/shaders/fullscreen.vert
    ${CMAKE_CURRENT_SOURCE_DIR}/shaders/skybox.frag
    ${CMAKE_CURRENT_SOURCE_DIR}/shaders/skybox_layered.geom
    ${CMAKE_CURRENT_SOURCE_DIR}/shaders/cube_faces.geom
    ${CMAKE_CURRENT_SOURCE_DIR}/shaders/cube_convert.frag
    ${CMAKE_CURRENT_SOURCE_DIR}/shaders/prefilter.frag
    ${CMAKE_CURRENT_SOURCE_DIR}/shaders/cube_downsample.frag
    ${CMAKE_CURRENT_SOURCE_DIR}/shaders/debug_lines.vert
    ${CMAKE_CURRENT_SOURCE_DIR}/shaders/debug_lines.frag
    ${CMAKE_CURRENT_SOURCE_DIR}/shaders/debug_color.frag
    ${CMAKE_CURRENT_SOURCE_DIR}/shaders/reflection_blur.frag
    ${CMAKE_CURRENT_SOURCE_DIR}/shaders/display.frag
    ${CMAKE_CURRENT_SOURCE_DIR}/shaders/ssr_pyramid.frag
    ${CMAKE_CURRENT_SOURCE_DIR}/shaders/ssr_trace.frag
    ${CMAKE_CURRENT_SOURCE_DIR}/shaders/ssr_resolve.frag)
speculum_validate_shaders(TARGET speculum_shader_check FILES ${SHADER_FILES})

# The default scene and the model it shows travel inside the library.
set(DEFAULT_SCENE_FILES
    ${CMAKE_CURRENT_SOURCE_DIR}/resources/default_scene.json
    ${PROJECT_SOURCE_DIR}/assets/models/Suzanne/Suzanne.gltf
    ${PROJECT_SOURCE_DIR}/assets/models/Suzanne/Suzanne.bin
    ${PROJECT_SOURCE_DIR}/assets/models/Suzanne/Suzanne_BaseColor.png
    ${PROJECT_SOURCE_DIR}/assets/models/Suzanne/Suzanne_MetallicRoughness.png
    # The environment of a scene built around a model (speculum/model_scene.hpp).
    ${PROJECT_SOURCE_DIR}/assets/environments/venice_sunset_1k.hdr)

# One table holds every embedded file, named as the code looks it up.
set(embedded)
foreach(file IN LISTS SHADER_FILES)
    file(RELATIVE_PATH name "${CMAKE_CURRENT_SOURCE_DIR}" "${file}")
    list(APPEND embedded "${name}=${file}")
endforeach()
foreach(file IN LISTS DEFAULT_SCENE_FILES)
    if(file MATCHES "/assets/")
        file(RELATIVE_PATH name "${PROJECT_SOURCE_DIR}/assets" "${file}")
    else()
        get_filename_component(name "${file}" NAME)
    endif()
    list(APPEND embedded "${name}=${file}")
endforeach()
speculum_embed(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/embedded_resources.cpp ENTRIES ${embedded})

add_library(speculum
    math/reflection.cpp
    math/projection.cpp
    scene/files.cpp
    scene/scene.cpp
    scene/shapes.cpp
    scene/model_import.cpp
    scene/gltf_nodes.cpp
    scene/model_scene.cpp
    scene/gltf_checks.cpp
    scene/strict_json.cpp
    scene/json_document.cpp
    scene/overrides.cpp
    scene/scene_reader.cpp
    scene/scene_loader.cpp
    scene/schema.cpp
    image/image_io.cpp
    image/image_decode.cpp
    image/radiance_hdr.cpp
    image/image_write.cpp
    image/output_file.cpp
    gl/objects.cpp
    gl/program.cpp
    gl/state.cpp
    gl/framebuffer.cpp
    gl/debug.cpp
    platform/egl_context.cpp
    render/gpu_scene.cpp
    render/mesh_order.cpp
    render/programs.cpp
    render/cube_maps.cpp
    render/probe_pass.cpp
    render/view.cpp
    render/frame_plan.cpp
    render/render_target.cpp
    render/profiler.cpp
    render/draw_context.cpp
    render/scene_pass.cpp
    render/mirror_pass.cpp
    render/reflection_texture.cpp
    render/shadow_maps.cpp
    render/debug_pass.cpp
    render/ssr_pass.cpp
    render/renderer.cpp
    # ---- reference tracer (src/trace): begin
    trace/embree_scene.cpp
    trace/environment.cpp
    trace/tracer.cpp
    image/exr_write.cpp
    # ---- reference tracer: end
    # ---- comparison and metrics (src/compare): begin
    compare/metrics.cpp
    compare/pictures.cpp
    compare/report.cpp
    # ---- comparison and metrics: end
    ${CMAKE_CURRENT_BINARY_DIR}/embedded_resources.cpp)
add_library(speculum::speculum ALIAS speculum)
if(TARGET speculum_shader_check)
    add_dependencies(speculum speculum_shader_check)
endif()

target_include_directories(speculum
    PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
    PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(speculum
    PUBLIC glm::glm
    PRIVATE PkgConfig::EPOXY PkgConfig::EGL PkgConfig::STB nlohmann_json::nlohmann_json
            TinyGLTF::TinyGLTF tinyobjloader::tinyobjloader embree TBB::tbb tinyexr::tinyexr
            meshoptimizer::meshoptimizer)
target_compile_options(speculum PRIVATE ${SPECULUM_WARNINGS})
set_target_properties(speculum PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}
                                          POSITION_INDEPENDENT_CODE ON)
