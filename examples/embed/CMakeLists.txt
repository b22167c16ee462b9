# A stand-alone project using an installed Speculum:
#   cmake -S examples/embed -B build/embed -DCMAKE_PREFIX_PATH=<install prefix> && cmake --build build/embed
cmake_minimum_required(VERSION 3.25)
project(speculum_embed_example LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(speculum CONFIG REQUIRED)
add_executable(embed_example main.cpp)
target_link_libraries(embed_example PRIVATE speculum::speculum)
