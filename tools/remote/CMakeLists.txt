# curio_remote: a client of curio-server's API (HTTP and WebSocket over
# Boost.Beast, every exchange under a deadline and a size bound), for
# `curio remote`. It knows the API's conventions (JSON, problems, streams),
# not its routes' meaning, and nothing of the CLI.
add_library(curio_remote
  server_url.cc
  deadline_io.cc
  http_client.cc
  problem.cc
  event_stream.cc
  remote_api.cc)
target_include_directories(curio_remote PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(curio_remote PUBLIC curio_core Threads::Threads)
target_compile_options(curio_remote PRIVATE ${CURIO_WARNINGS})
target_compile_definitions(curio_remote PUBLIC BOOST_BEAST_USE_STD_STRING_VIEW)
