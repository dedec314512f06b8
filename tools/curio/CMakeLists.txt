# The `curio` command line: adapters from flags and files to the core library.
add_executable(curio
  main.cc
  kernel_option.cc
  world_options.cc
  world_command.cc
  demo_command.cc
  label_image.cc
  progress_bar.cc
  data_paths.cc
  vocab_command.cc
  mosaic_command.cc
  words_command.cc
  map_words.cc
  explore_command.cc
  explore_options.cc
  parameter_flags.cc
  sweep_command.cc
  probe_command.cc)
target_link_libraries(curio PRIVATE curio_core curio_json ${OpenCV_LIBS})
target_include_directories(curio PRIVATE ${OpenCV_INCLUDE_DIRS})
target_compile_options(curio PRIVATE ${CURIO_WARNINGS})
target_compile_definitions(curio PRIVATE CURIO_SOURCE_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
