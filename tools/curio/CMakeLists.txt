# The `curio` command line: adapters from flags and files to the core library.
# Flags generated from parameter tables and the progress bar, shared by the
# local commands and `curio remote`.
add_library(curio_cli_parts STATIC
  parameter_flags.cc
  progress_bar.cc)
target_link_libraries(curio_cli_parts PUBLIC curio_core)
target_compile_options(curio_cli_parts PRIVATE ${CURIO_WARNINGS})

# `curio remote`: the API of a curio-server from the shell, on the client in
# tools/remote/. A library so its pure parts are unit-tested.
add_library(curio_remote_cli STATIC
  remote/exit_codes.cc
  remote/table_text.cc
  remote/record_text.cc
  remote/result_tables.cc
  remote/remote_options.cc
  remote/remote_output.cc
  remote/follow.cc
  remote/run_commands.cc
  remote/maps_commands.cc
  remote/sessions_commands.cc
  remote/experiments_commands.cc
  remote/remote_command.cc)
target_link_libraries(curio_remote_cli PUBLIC curio_remote curio_cli_parts curio_json)
target_compile_options(curio_remote_cli PRIVATE ${CURIO_WARNINGS})

add_executable(curio
  main.cc
  kernel_option.cc
  world_options.cc
  world_command.cc
  demo_command.cc
  label_image.cc
  data_paths.cc
  vocab_command.cc
  mosaic_command.cc
  words_command.cc
  map_words.cc
  explore_command.cc
  explore_options.cc
  sweep_command.cc
  probe_command.cc)
target_link_libraries(curio PRIVATE curio_remote_cli curio_cli_parts curio_core curio_json ${OpenCV_LIBS})
target_include_directories(curio PRIVATE ${OpenCV_INCLUDE_DIRS})
target_compile_options(curio PRIVATE ${CURIO_WARNINGS})
target_compile_definitions(curio PRIVATE CURIO_SOURCE_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
