# curio-server: the HTTP adapter over the core library (Boost.Beast, SQLite, JSON).
# The layers, bottom up: log/ errors/ store/ (persistence) → maps/ sessions/
# experiments/ (the typed services, no HTTP, no JSON) → wire/ (their JSON) → http/ (Beast)
# and stream/ (viewers) → api/ (one unit per resource) → app/ (assembly).
find_package(SQLite3 REQUIRED)
find_package(LibArchive REQUIRED)  # Debian's libarchive-dev: results as one ZIP
add_library(curio_server_lib
  log/logger.cc
  store/database.cc
  store/data_folder.cc
  store/map_store.cc
  store/session_store.cc
  store/experiment_store.cc
  maps/upload_checks.cc
  maps/map_catalog.cc
  sessions/session_state.cc
  sessions/session_request.cc
  sessions/live_view.cc
  sessions/session.cc
  sessions/session_queries.cc
  sessions/session_results.cc
  sessions/early_evaluation.cc
  sessions/parked_labels.cc
  sessions/run_view_file.cc
  sessions/session_service.cc
  experiments/experiment_request.cc
  experiments/experiment_state.cc
  experiments/experiment_results.cc
  experiments/experiment_service.cc
  experiments/experiment_restore.cc
  wire/map_json.cc
  wire/session_json.cc
  wire/zip_archive.cc
  wire/experiment_json.cc
  http/url.cc
  http/upload_body.cc
  http/request_guard.cc
  http/response.cc
  http/router.cc
  http/static_files.cc
  http/http_server.cc
  http/http_connection.cc
  stream/stream_hub.cc
  stream/websocket_viewer.cc
  api/json_body.cc
  api/map_routes.cc
  api/session_routes.cc
  api/catalogue_routes.cc
  api/health_routes.cc
  api/session_stream.cc
  api/stream_endpoint.cc
  api/experiment_routes.cc
  api/experiment_stream.cc
  app/server_app.cc)
target_include_directories(curio_server_lib PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(curio_server_lib PUBLIC curio_core curio_json SQLite::SQLite3 LibArchive::LibArchive Threads::Threads)
target_compile_options(curio_server_lib PRIVATE ${CURIO_WARNINGS})
target_compile_definitions(curio_server_lib PUBLIC BOOST_BEAST_USE_STD_STRING_VIEW)

add_executable(curio-server curio_server_main.cc)
target_link_libraries(curio-server PRIVATE curio_server_lib)
target_compile_options(curio-server PRIVATE ${CURIO_WARNINGS})
target_compile_definitions(curio-server PRIVATE CURIO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
