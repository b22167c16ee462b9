# libFuzzer targets for every file format Speculum reads (docs/fuzzing.md). Clang only.
# The library is built with coverage instrumentation and ASan/UBSan so that the fuzzer sees its
# branches and any memory or undefined-behaviour error aborts the run; the targets link libFuzzer.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "SPECULUM_BUILD_FUZZERS needs clang (use the 'fuzz' preset)")
endif()

set(FUZZ_SANITIZERS -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
target_compile_options(speculum PRIVATE -fsanitize=fuzzer-no-link ${FUZZ_SANITIZERS})

set(FUZZ_TARGETS scene gltf glb obj hdr image)
add_custom_target(speculum_fuzzers)
foreach(name IN LISTS FUZZ_TARGETS)
    add_executable(fuzz_${name} fuzz_${name}.cpp)
    target_include_directories(fuzz_${name} PRIVATE ${PROJECT_SOURCE_DIR}/src)
    target_compile_options(fuzz_${name} PRIVATE -fsanitize=fuzzer ${FUZZ_SANITIZERS} ${SPECULUM_WARNINGS})
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer ${FUZZ_SANITIZERS})
    target_link_libraries(fuzz_${name} PRIVATE speculum::speculum)
    set_target_properties(fuzz_${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
    add_dependencies(speculum_fuzzers fuzz_${name})
endforeach()
