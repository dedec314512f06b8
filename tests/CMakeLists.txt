include(GoogleTest)

# One test binary per concept folder keeps link times short and failures easy to place.
function(curio_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE curio_core GTest::gtest GTest::gtest_main)
  target_compile_options(${name} PRIVATE ${CURIO_WARNINGS})
  # Labelled with the binary's name: `ctest -L '^server_test$'` runs one binary's tests (scripts/sanitize.sh).
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${name})
endfunction()

curio_test(core_grid_test core/cell_grid_test.cc core/cell_words_test.cc)
curio_test(core_simd_test core/kernel_choice_test.cc)
curio_test(core_model_test
  core/topic_model_test.cc
  core/exact_posterior_test.cc
  core/refinement_test.cc
  core/perplexity_test.cc
  core/model_file_test.cc
  core/batch_learning_test.cc
  core/frozen_labeler_test.cc
  core/map_labels_file_test.cc
  core/payload_reader_test.cc)
curio_test(core_world_test core/generative_world_test.cc)
curio_test(core_eval_test core/mutual_information_test.cc core/topic_alignment_test.cc core/signed_rank_test.cc)

add_test(NAME curio_cli COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tools/curio_cli_test.sh $<TARGET_FILE:curio>)

curio_test(core_words_test core/map_image_test.cc core/word_extractor_test.cc core/texture_mosaic_test.cc
  core/dense_orb_test.cc)
target_compile_definitions(core_words_test PRIVATE CURIO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_test(NAME curio_words_cli
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tools/curio_words_cli_test.sh $<TARGET_FILE:curio> ${PROJECT_SOURCE_DIR})
curio_test(core_explore_test core/exploration_test.cc core/sweep_test.cc core/parameter_test.cc
  core/surprise_planner_test.cc)
add_test(NAME curio_explore_cli
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tools/curio_explore_cli_test.sh $<TARGET_FILE:curio> ${PROJECT_SOURCE_DIR})

# `curio remote`'s pure parts and its HTTP client (against a scripted loopback peer).
curio_test(remote_test tools/remote_url_test.cc tools/remote_problem_test.cc tools/remote_tables_test.cc
  tools/remote_http_test.cc)
target_link_libraries(remote_test PRIVATE curio_remote_cli)

function(curio_server_test name)
  curio_test(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE curio_server_lib)
  target_compile_definitions(${name} PRIVATE CURIO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endfunction()
curio_server_test(server_test server/router_test.cc server/map_service_test.cc server/loopback_test.cc
  server/session_routes_test.cc server/session_service_test.cc server/stream_test.cc server/hardening_test.cc
  server/store_test.cc server/session_api_test.cc server/parked_labels_test.cc server/run_view_file_test.cc)
curio_server_test(experiment_test server/experiment_request_test.cc server/experiment_routes_test.cc
  server/experiment_stream_test.cc)

if(CURIO_FUZZ)
  add_subdirectory(fuzz)
endif()

# One run report for every front end: the CLI and the server write the same summary.
add_test(NAME cli_equals_server
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tools/cli_equals_server_test.sh $<TARGET_FILE:curio> $<TARGET_FILE:curio-server>
          ${PROJECT_SOURCE_DIR})

# One sweep for both front ends: `curio sweep` and a server experiment write the same runs.csv.
add_test(NAME cli_sweep_equals_experiment
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tools/cli_sweep_equals_experiment_test.sh $<TARGET_FILE:curio>
          $<TARGET_FILE:curio-server> ${PROJECT_SOURCE_DIR})

# `curio remote` against a live server with a token: every subcommand, --json as
# the server sent it, CSV tables as the server's, and every exit status.
add_test(NAME curio_remote
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tools/curio_remote_test.sh $<TARGET_FILE:curio> $<TARGET_FILE:curio-server>
          ${PROJECT_SOURCE_DIR})
set_tests_properties(curio_remote PROPERTIES TIMEOUT 300)

# Faults against the server's binary (scripts/faults/): kill -9 during an
# upload, an extraction, stepping and results; a full disk; a read-only folder;
# a busy port. Alone (it times kills and mounts tmpfs, so it runs as root, as CI
# does). CURIO_FAULTS_KNOWN names the checks of known, reported defects: they
# print XFAIL, and fail the test once they pass (drop them from the list then).
add_test(NAME server_faults COMMAND ${PROJECT_SOURCE_DIR}/scripts/faults/run.sh --build ${CMAKE_BINARY_DIR})
set_tests_properties(server_faults PROPERTIES RUN_SERIAL TRUE TIMEOUT 600 LABELS "faults;serial"
  ENVIRONMENT "CURIO_FAULTS_KNOWN=")
# curio-load for 10 s (2 sessions x 2 viewers at the default budget and period)
# so it keeps working; alone, as it reads the clock.
add_test(NAME curio_load_smoke
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tools/curio_load_smoke_test.sh $<TARGET_FILE:curio-load>
    $<TARGET_FILE:curio-server> $<TARGET_FILE:curio> ${PROJECT_SOURCE_DIR})
set_tests_properties(curio_load_smoke PROPERTIES RUN_SERIAL TRUE TIMEOUT 180 LABELS "load;serial")

# The web client (web/): its pure logic under Node, and end-to-end in Debian's
# Chromium through playwright-core (tests/web/README.md). Node is required:
# a browser test that silently disappears would be a test that cannot fail.
find_program(CURIO_NODE node REQUIRED)
add_test(NAME web_client_logic COMMAND ${CURIO_NODE} --test ${CMAKE_CURRENT_SOURCE_DIR}/web/run_state.test.mjs
  ${CMAKE_CURRENT_SOURCE_DIR}/web/stream.test.mjs ${CMAKE_CURRENT_SOURCE_DIR}/web/format.test.mjs)
add_test(NAME web_e2e COMMAND ${CURIO_NODE} --test --test-reporter=spec ${CMAKE_CURRENT_SOURCE_DIR}/web/e2e.test.mjs
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(web_e2e PROPERTIES
  ENVIRONMENT "CURIO_BUILD_DIR=${CMAKE_BINARY_DIR};CURIO_ARTIFACTS=${CMAKE_BINARY_DIR}/web-artifacts"
  # It runs a server and a browser and reads the clock: alone, so other tests cannot starve it.
  RUN_SERIAL TRUE TIMEOUT 900)

# The container image (docker/, docs/container.md): docker/Dockerfile built from
# this tree with podman and smoke-tested, the demo variant too. Only when asked
# for (-DCURIO_TEST_IMAGE=ON; scripts/run-tests.sh --image): it debootstraps a
# base, compiles the project again inside the image and downloads its packages,
# about 20 minutes on two shared cores (docs/container.md), which CI's budget cannot hold beside the
# rest. Alone: it takes both cores and runs a server. Needs root and
# scripts/install-deps.sh --container.
if(CURIO_TEST_IMAGE)
  add_test(NAME docker_image COMMAND ${PROJECT_SOURCE_DIR}/docker/test-image.sh --demo)
  set_tests_properties(docker_image PROPERTIES RUN_SERIAL TRUE TIMEOUT 3600 LABELS "docker;serial")
endif()

# The API's contract: live responses of curio-server against api/openapi.yaml
# (Debian's python3-jsonschema and python3-yaml; scripts/install-deps.sh --test).
add_test(NAME api_contract
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/api/openapi_live_test.py $<TARGET_FILE:curio-server>
  $<TARGET_FILE:curio> ${PROJECT_SOURCE_DIR})
set_tests_properties(api_contract PROPERTIES TIMEOUT 300)

# The Python client (api/python/, curio_client) against live servers its tests
# start themselves, and docs/api.md's curl, Python (and `curio remote`) examples
# run as written (Debian's python3-pytest, python3-requests, python3-websockets;
# scripts/install-deps.sh --test). pytest keeps its temporaries in the build folder
# (--basetemp, emptied at each run; pytest makes only its last part).
set(CURIO_PYTEST_ENV CURIO_SERVER_BIN=$<TARGET_FILE:curio-server> CURIO_BIN=$<TARGET_FILE:curio>
    CURIO_SOURCE_DIR=${PROJECT_SOURCE_DIR} PYTHONDONTWRITEBYTECODE=1)
add_test(NAME python_client
  COMMAND ${CMAKE_COMMAND} -E env ${CURIO_PYTEST_ENV} /usr/bin/python3 -m pytest -q -p no:cacheprovider
          --basetemp=${CMAKE_BINARY_DIR}/pytest-python_client --rootdir=${PROJECT_SOURCE_DIR}/api/python
          ${PROJECT_SOURCE_DIR}/api/python/tests)
set_tests_properties(python_client PROPERTIES TIMEOUT 300)
add_test(NAME api_docs_examples
  COMMAND ${CMAKE_COMMAND} -E env ${CURIO_PYTEST_ENV} /usr/bin/python3 -m pytest -q -p no:cacheprovider -rs
          --basetemp=${CMAKE_BINARY_DIR}/pytest-api_docs_examples --rootdir=${CMAKE_CURRENT_SOURCE_DIR}/api
          ${CMAKE_CURRENT_SOURCE_DIR}/api/docs_examples_test.py)
set_tests_properties(api_docs_examples PROPERTIES TIMEOUT 300)

# Experiments in the browser: started from the form, watched until finished (tests/web/experiments_e2e.test.mjs).
add_test(NAME web_e2e_experiments
  COMMAND ${CURIO_NODE} --test --test-reporter=spec ${CMAKE_CURRENT_SOURCE_DIR}/web/experiments_e2e.test.mjs
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(web_e2e_experiments PROPERTIES
  ENVIRONMENT "CURIO_BUILD_DIR=${CMAKE_BINARY_DIR};CURIO_ARTIFACTS=${CMAKE_BINARY_DIR}/web-artifacts"
  RUN_SERIAL TRUE TIMEOUT 600)
