add_executable(speculum_cli speculum/main.cpp speculum/commands.cpp speculum/trace_command.cpp
               speculum/compare_command.cpp)
set_target_properties(speculum_cli PROPERTIES OUTPUT_NAME speculum RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_link_libraries(speculum_cli PRIVATE speculum::speculum CLI11::CLI11 nlohmann_json::nlohmann_json)
target_compile_options(speculum_cli PRIVATE ${SPECULUM_WARNINGS})
target_compile_definitions(speculum_cli PRIVATE SPECULUM_VERSION="${PROJECT_VERSION}")
# Installed, the program finds libspeculum beside it, whatever the prefix.
file(RELATIVE_PATH lib_from_bin "/${CMAKE_INSTALL_BINDIR}" "/${CMAKE_INSTALL_LIBDIR}")
set_target_properties(speculum_cli PROPERTIES INSTALL_RPATH "$ORIGIN/${lib_from_bin}")
install(TARGETS speculum_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# The viewer (speculum view): GLFW and Dear ImGui live here, in the front end; libspeculum knows
# neither. Its GL-free half (camera math, settings, scripts, the session) is a library of its own
# so that unit tests link it without a window.
if(SPECULUM_BUILD_VIEWER)
    find_package(glfw3 CONFIG REQUIRED)
    pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)

    add_library(speculum_viewer_core STATIC
        speculum/viewer/camera_controller.cpp
        speculum/viewer/controls.cpp
        speculum/viewer/settings.cpp
        speculum/viewer/script.cpp
        speculum/viewer/scene_watch.cpp
        speculum/viewer/session.cpp)
    target_include_directories(speculum_viewer_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/speculum)
    target_link_libraries(speculum_viewer_core PUBLIC speculum::speculum nlohmann_json::nlohmann_json)
    target_compile_options(speculum_viewer_core PRIVATE ${SPECULUM_WARNINGS})

    add_library(speculum_viewer STATIC
        speculum/viewer/window.cpp
        speculum/viewer/panel.cpp
        speculum/viewer/viewer.cpp)
    target_link_libraries(speculum_viewer PUBLIC speculum_viewer_core
                          PRIVATE glfw PkgConfig::IMGUI PkgConfig::EPOXY ${CMAKE_DL_LIBS})
    target_compile_options(speculum_viewer PRIVATE ${SPECULUM_WARNINGS})

    target_link_libraries(speculum_cli PRIVATE speculum_viewer)
    target_compile_definitions(speculum_cli PRIVATE SPECULUM_HAVE_VIEWER)
    target_include_directories(speculum_cli PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/speculum)
endif()
