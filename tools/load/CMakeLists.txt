# curio-load: holds sessions and viewers on a loopback curio-server for a
# bounded time and reports late steps, delivery latency, RSS and errors.
add_executable(curio-load
  main.cc
  loopback_address.cc
  server_process.cc
  http_call.cc
  viewer_pool.cc
  load_trial.cc
  trial_report.cc
  process_memory.cc)
target_include_directories(curio-load PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(curio-load PRIVATE Threads::Threads)
target_compile_options(curio-load PRIVATE ${CURIO_WARNINGS})
target_compile_definitions(curio-load PRIVATE BOOST_BEAST_USE_STD_STRING_VIEW)
