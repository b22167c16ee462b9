find_package(benchmark CONFIG REQUIRED)
add_executable(speculum_benchmarks render_benchmark.cpp)
target_link_libraries(speculum_benchmarks PRIVATE speculum::speculum benchmark::benchmark)
target_include_directories(speculum_benchmarks PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_compile_options(speculum_benchmarks PRIVATE ${SPECULUM_WARNINGS})

# Memory and GL objects over many frames (benchmarks/soak.cpp); a short run is a test.
add_executable(speculum_soak soak.cpp)
target_link_libraries(speculum_soak PRIVATE speculum::speculum CLI11::CLI11 nlohmann_json::nlohmann_json PkgConfig::EPOXY)
target_include_directories(speculum_soak PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_compile_definitions(speculum_soak PRIVATE SPECULUM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_compile_options(speculum_soak PRIVATE ${SPECULUM_WARNINGS})

# A Speculum scene as POV-Ray 3.7 SDL, for timing `speculum trace` against POV-Ray
# (benchmarks/trace_vs_povray.sh, benchmarks/README.md).
add_executable(speculum_povray_export povray_export.cpp)
target_link_libraries(speculum_povray_export PRIVATE speculum::speculum CLI11::CLI11)
target_compile_options(speculum_povray_export PRIVATE ${SPECULUM_WARNINGS})
