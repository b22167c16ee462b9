cmake_minimum_required(VERSION 3.25)
project(speculum VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(SPECULUM_BUILD_TESTS "Build the tests" ON)
option(SPECULUM_BUILD_VIEWER "Build the windowed viewer (GLFW, Dear ImGui)" ON)
option(SPECULUM_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(SPECULUM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SPECULUM_BUILD_FUZZERS "Build the libFuzzer targets (clang; see docs/fuzzing.md)" OFF)

include(GNUInstallDirs)
include(cmake/Embed.cmake)

if(SPECULUM_SANITIZE)
    add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
    add_link_options(-fsanitize=address,undefined)
endif()

find_package(PkgConfig REQUIRED)
pkg_check_modules(EPOXY REQUIRED IMPORTED_TARGET epoxy)
pkg_check_modules(EGL REQUIRED IMPORTED_TARGET egl)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
find_package(glm CONFIG REQUIRED)
find_package(nlohmann_json CONFIG REQUIRED)
find_package(TinyGLTF CONFIG REQUIRED)
find_package(tinyobjloader CONFIG REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
# The reference ray tracer (src/trace): Embree 3 for rays, oneTBB for tiles, tinyexr for EXR output.
find_package(embree 3 CONFIG REQUIRED)
find_package(TBB CONFIG REQUIRED)
find_package(tinyexr CONFIG REQUIRED)
# Clusters, vertex-cache and overdraw order of the meshes the GPU draws, reflection LODs
# (src/render/mesh_order.cpp).
find_package(meshoptimizer CONFIG REQUIRED)

set(SPECULUM_WARNINGS -Wall -Wextra -Wpedantic -Wshadow)

add_executable(speculum_embed_tool tools/embed.cpp)

add_subdirectory(src)
add_subdirectory(apps)
add_subdirectory(examples)

if(SPECULUM_BUILD_TESTS)
    enable_testing()
    add_subdirectory(tests)
endif()
if(SPECULUM_BUILD_BENCHMARKS)
    add_subdirectory(benchmarks)
endif()
if(SPECULUM_BUILD_FUZZERS)
    add_subdirectory(tests/fuzz)
endif()

# find_package(speculum) for programs that embed the library. These rules form the install
# component "library" (`cmake --install <dir> --component library`), which needs the speculum
# target alone built: scripts/test.sh installs the static preset that way.
include(CMakePackageConfigHelpers)
install(TARGETS speculum EXPORT speculumTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT library
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT library
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT library
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY include/speculum DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} COMPONENT library)
install(EXPORT speculumTargets NAMESPACE speculum::
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/speculum COMPONENT library)
# A static libspeculum brings its private dependencies along as link dependencies; the package
# config then has to find them too (cmake/speculumConfig.cmake.in).
get_target_property(speculum_type speculum TYPE)
if(speculum_type STREQUAL "STATIC_LIBRARY")
    set(SPECULUM_STATIC_LIBRARY ON)
else()
    set(SPECULUM_STATIC_LIBRARY OFF)
endif()
configure_package_config_file(cmake/speculumConfig.cmake.in
        "${CMAKE_CURRENT_BINARY_DIR}/speculumConfig.cmake"
        INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/speculum)
write_basic_package_version_file("${CMAKE_CURRENT_BINARY_DIR}/speculumConfigVersion.cmake"
        COMPATIBILITY SameMinorVersion)
install(FILES "${CMAKE_CURRENT_BINARY_DIR}/speculumConfig.cmake"
              "${CMAKE_CURRENT_BINARY_DIR}/speculumConfigVersion.cmake"
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/speculum COMPONENT library)
