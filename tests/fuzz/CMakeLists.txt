# libFuzzer targets (clang): fuzz_<target>.c. The replay driver runs each target's corpus
# (seeds + regressions) through the same entry point in CTest, with any compiler.
set(DACVOX_FUZZ_CORPUS "${CMAKE_CURRENT_SOURCE_DIR}/corpus")

if(DACVOX_BUILD_FUZZERS)
  if(NOT CMAKE_C_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "DACVOX_BUILD_FUZZERS needs clang (CC=clang)")
  endif()
  add_executable(fuzz_vox_read fuzz_vox_read.c)
  target_link_libraries(fuzz_vox_read PRIVATE dacvox_internal)
  target_compile_options(fuzz_vox_read PRIVATE ${DACVOX_WARNINGS} -fsanitize=fuzzer,address,undefined)
  target_link_options(fuzz_vox_read PRIVATE -fsanitize=fuzzer,address,undefined)
endif()

if(DACVOX_BUILD_TESTS)
  add_executable(replay_vox_read replay_vox_read.c fuzz_vox_read.c)
  target_link_libraries(replay_vox_read PRIVATE dacvox_internal)
  target_compile_options(replay_vox_read PRIVATE ${DACVOX_WARNINGS})
  add_test(NAME replay_vox_read COMMAND replay_vox_read "${DACVOX_FUZZ_CORPUS}/vox")
  set_tests_properties(replay_vox_read PROPERTIES TIMEOUT 300)
endif()
