add_executable(curio main.cc)
target_link_libraries(curio PRIVATE curio_core)
target_compile_options(curio PRIVATE ${CURIO_WARNINGS})
