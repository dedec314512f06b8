# curio_core: the topic model, words, planners, exploration and evaluation.
# No network code and no JSON: adapters live in server/ and tools/. OpenCV is
# used for image decoding and the word extractors only.
add_library(curio_core
  grid/cell_grid.cc
  words/cell_words.cc
  model/topic_model_params.cc
  model/topic_word_model.cc
  model/topic_model.cc
  model/gibbs_kernel.cc
  model/gibbs_kernel_portable.cc
  model/refinement.cc
  model/continuous_refiner.cc
  model/batch_learning.cc
  model/frozen_labeler.cc
  model/map_labels_file.cc
  model/perplexity.cc
  model/candidate_surprise.cc
  model/model_file.cc
  io/checked_file.cc
  io/atomic_file.cc
  world/generative_world.cc
  eval/mutual_information.cc
  eval/topic_alignment.cc
  eval/signed_rank.cc
  eval/paired_comparison.cc
  render/palette.cc
  render/run_pictures.cc
  render/line_chart.cc
  render/sweep_plots.cc
  image/image_header.cc
  image/map_image.cc
  image/gimp_pattern.cc
  world/texture_mosaic.cc
  features/nearest_centre.cc
  simd/kernel_choice.cc
  util/allocator_tuning.cc
  util/version.cc
  util/utc_time.cc
  explore/planner.cc
  explore/exploration.cc
  explore/run_evaluation.cc
  explore/sweep.cc
  explore/run_parameters.cc
  params/parameter.cc
  report/checkpoints.cc
  report/run_report.cc
  report/run_files.cc
  report/sweep_table.cc
  report/sweep_statistics.cc
  report/sweep_aggregate.cc
  features/nearest_centre_portable.cc
  features/texton_filter_bank.cc
  features/dictionaries.cc
  features/dense_orb.cc
  features/word_extractor.cc
  features/vocabulary_training.cc
)
target_include_directories(curio_core PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_options(curio_core PRIVATE ${CURIO_WARNINGS})
target_compile_definitions(curio_core PRIVATE CURIO_VERSION="${PROJECT_VERSION}")
target_link_libraries(curio_core PUBLIC Threads::Threads ${OpenCV_LIBS})
target_include_directories(curio_core SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})

# The vector kernels are compiled with their own flags, whatever the global
# -march, and chosen at run time (core/simd/kernel_choice.cc), so the same
# binary runs on CPUs without them. The rest of the library — the portable
# kernels included — gets only the global flags.
include(CheckCXXCompilerFlag)
check_cxx_compiler_flag("-mavx2 -mfma -mpopcnt" CURIO_COMPILER_HAS_AVX2)
check_cxx_compiler_flag("-mavx512f -mavx512dq -mavx512bw -mavx512vl" CURIO_COMPILER_HAS_AVX512)
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  if(CURIO_COMPILER_HAS_AVX2)
    target_sources(curio_core PRIVATE model/gibbs_kernel_avx2.cc features/nearest_centre_avx2.cc
      features/nearest_hamming_popcnt.cc)
    # No FMA in the Gibbs kernel: the portable twin multiplies and adds separately.
    set_source_files_properties(model/gibbs_kernel_avx2.cc PROPERTIES COMPILE_OPTIONS "-mavx2")
    # FMA in the Euclidean search: the portable twin uses std::fmaf in the same order.
    set_source_files_properties(features/nearest_centre_avx2.cc PROPERTIES COMPILE_OPTIONS "-mavx2;-mfma")
    set_source_files_properties(features/nearest_hamming_popcnt.cc PROPERTIES COMPILE_OPTIONS "-mpopcnt")
    target_compile_definitions(curio_core PRIVATE CURIO_HAVE_AVX2_KERNEL)
  endif()
  if(CURIO_COMPILER_HAS_AVX512)
    target_sources(curio_core PRIVATE model/gibbs_kernel_avx512.cc features/nearest_centre_avx512.cc)
    # GCC 12's own AVX-512 headers trip -W(maybe-)uninitialized (their _mm512_undefined
    # helpers), not our code, so those warnings are off for these files (clang,
    # for the sanitizer builds, knows only the second name).
    set(avx512_quiet "-Wno-uninitialized")
    if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
      list(APPEND avx512_quiet "-Wno-maybe-uninitialized")
    endif()
    set_source_files_properties(model/gibbs_kernel_avx512.cc PROPERTIES
      COMPILE_OPTIONS "-mavx512f;-mavx512dq;-mavx512bw;-mavx512vl;${avx512_quiet}")
    set_source_files_properties(features/nearest_centre_avx512.cc PROPERTIES
      COMPILE_OPTIONS "-mavx512f;-mavx512dq;-mavx512bw;-mavx512vl;-mfma;${avx512_quiet}")
    target_compile_definitions(curio_core PRIVATE CURIO_HAVE_AVX512_KERNEL)
  endif()
endif()
