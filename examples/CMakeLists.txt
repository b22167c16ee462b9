add_executable(speculum_embed_example embed/main.cpp)
target_link_libraries(speculum_embed_example PRIVATE speculum::speculum)
target_compile_options(speculum_embed_example PRIVATE ${SPECULUM_WARNINGS})
