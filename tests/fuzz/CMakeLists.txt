# libFuzzer targets (clang; scripts/sanitize.sh builds them with ASan and UBSan).
# Each runs in CTest for CURIO_FUZZ_SECONDS from its committed seed corpus
# (tests/fuzz/corpus/<name>), growing a working corpus in the build folder;
# every input that ever crashed a target is kept in tests/fuzz/regressions/<name>
# and replayed first.
set(CURIO_FUZZ_SECONDS 30 CACHE STRING "How long each fuzz target runs in CTest")

# curio_fuzz_target(name [dictionary...]): dictionaries are tests/fuzz/dictionaries/<d>.dict.
function(curio_fuzz_target name)
  set(dictionaries "")
  foreach(d ${ARGN})
    list(APPEND dictionaries ${CMAKE_CURRENT_SOURCE_DIR}/dictionaries/${d}.dict)
  endforeach()
  add_executable(fuzz_${name} fuzz_${name}.cc)
  target_link_libraries(fuzz_${name} PRIVATE curio_server_lib)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  target_compile_options(fuzz_${name} PRIVATE ${CURIO_WARNINGS})
  target_compile_definitions(fuzz_${name} PRIVATE CURIO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  set(work ${CMAKE_BINARY_DIR}/fuzz-corpus/${name})
  set(regressions ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})
  add_test(NAME fuzz_${name}
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzzer.sh $<TARGET_FILE:fuzz_${name}> ${CURIO_FUZZ_SECONDS}
            ${work} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name} ${regressions} ${dictionaries})
  set_tests_properties(fuzz_${name} PROPERTIES TIMEOUT 900 LABELS fuzz)
endfunction()

curio_fuzz_target(request_target)
curio_fuzz_target(http_request)
# JSON inputs get JSON's grammar: without it, the stream-message target did not find
# #10's non-string "type" in 600 s (docs/fuzzing.md).
curio_fuzz_target(api_bodies json)
curio_fuzz_target(viewer_message json viewer_message)
curio_fuzz_target(image_decode)
curio_fuzz_target(model_file)
