# Benchmarks: one executable per measured concern, bench_<concern>.c.
file(GLOB DACVOX_BENCH_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/bench_*.c")
foreach(src ${DACVOX_BENCH_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE dacvox_internal)
  target_compile_definitions(${name} PRIVATE DACVOX_CORPUS_DIR="${PROJECT_SOURCE_DIR}/../shared/corpus")
endforeach()

# The input files of bench/cuda_trace.sh, whose CUDA side builds where nvcc is (the device tool).
if(TARGET dacvox_cli)
  add_executable(cuda_trace_prep cuda_trace_prep.c)
  target_link_libraries(cuda_trace_prep PRIVATE dacvox_cli)
  target_compile_options(cuda_trace_prep PRIVATE ${DACVOX_WARNINGS})
  # the files it writes, against what the CLI writes for the same scene
  if(DACVOX_BUILD_TESTS AND TARGET dacvox_tool AND CMAKE_HOST_UNIX)
    add_test(NAME test_cuda_trace_prep
      COMMAND bash ${PROJECT_SOURCE_DIR}/tests/cuda_trace_prep.sh $<TARGET_FILE:cuda_trace_prep>
              $<TARGET_FILE:dacvox_tool> ${CMAKE_CURRENT_BINARY_DIR}/cuda-trace-prep)
    # bench/gap_summary.sh (device_gap.sh's tables) on a real bench CSV, checked by Python
    find_program(DACVOX_PYTHON3 python3)
    if(DACVOX_PYTHON3)
      add_test(NAME test_gap_summary
        COMMAND bash ${PROJECT_SOURCE_DIR}/tests/gap_summary.sh $<TARGET_FILE:dacvox_tool>
                ${CMAKE_CURRENT_BINARY_DIR}/gap-summary)
    endif()
  endif()
endif()
