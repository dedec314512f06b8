# Benchmarks are built but never run by the test command; see README "Performance".
add_executable(curio_bench_topic_model topic_model_bench.cc reference_sampler.cc)
target_link_libraries(curio_bench_topic_model PRIVATE curio_core benchmark::benchmark)
target_compile_options(curio_bench_topic_model PRIVATE ${CURIO_WARNINGS})

add_executable(curio_bench_words words_bench.cc reference_words.cc)
target_link_libraries(curio_bench_words PRIVATE curio_core benchmark::benchmark)
target_compile_options(curio_bench_words PRIVATE ${CURIO_WARNINGS})
target_compile_definitions(curio_bench_words PRIVATE CURIO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(curio_bench_exploration exploration_bench.cc)
target_link_libraries(curio_bench_exploration PRIVATE curio_core benchmark::benchmark)
target_compile_options(curio_bench_exploration PRIVATE ${CURIO_WARNINGS})

add_executable(curio_bench_server server_bench.cc)
target_link_libraries(curio_bench_server PRIVATE curio_server_lib)
target_compile_options(curio_bench_server PRIVATE ${CURIO_WARNINGS})
target_compile_definitions(curio_bench_server PRIVATE CURIO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(curio_bench_results results_bench.cc)
target_link_libraries(curio_bench_results PRIVATE curio_server_lib)
target_compile_options(curio_bench_results PRIVATE ${CURIO_WARNINGS})

add_executable(curio_bench_session_list session_list_bench.cc)
target_link_libraries(curio_bench_session_list PRIVATE curio_server_lib benchmark::benchmark)
target_compile_options(curio_bench_session_list PRIVATE ${CURIO_WARNINGS})
target_compile_definitions(curio_bench_session_list PRIVATE CURIO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
