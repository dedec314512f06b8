# curio_json: the JSON forms of core's data that the CLI and the server share
# (parameters, run reports), so both write the same documents.
add_library(curio_json
  json_text.cc
  parameters_json.cc
  run_report_json.cc
  sweep_statistics_json.cc)
target_include_directories(curio_json PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(curio_json PUBLIC curio_core)
target_compile_options(curio_json PRIVATE ${CURIO_WARNINGS})
