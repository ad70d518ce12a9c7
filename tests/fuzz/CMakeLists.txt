# libFuzzer targets (clang): fuzz_<target>.c. The replay driver runs each target's corpus
# (seeds + regressions, corpus/<target>/, corpus/vox/ for vox_read) through the same entry point in CTest, with any
# compiler. tools/fuzz.sh builds and runs the fuzzers; make_seeds writes the seed inputs.
set(DACVOX_FUZZ_CORPUS "${CMAKE_CURRENT_SOURCE_DIR}/corpus")
set(DACVOX_FUZZ_TARGETS vox_read blob build cli)

# fuzz_cli drives the command-line tool's library; the others need only libdacvox.
function(dacvox_fuzz_link target name)
  if(name STREQUAL "cli")
    target_link_libraries(${target} PRIVATE dacvox_cli)
  else()
    target_link_libraries(${target} PRIVATE dacvox_internal)
  endif()
  target_compile_options(${target} PRIVATE ${DACVOX_WARNINGS})
endfunction()

if(DACVOX_BUILD_FUZZERS)
  if(NOT CMAKE_C_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "DACVOX_BUILD_FUZZERS needs clang (CC=clang)")
  endif()
  foreach(t ${DACVOX_FUZZ_TARGETS})
    add_executable(fuzz_${t} fuzz_${t}.c)
    dacvox_fuzz_link(fuzz_${t} ${t})
    target_compile_options(fuzz_${t} PRIVATE -fsanitize=fuzzer,address,undefined)
    target_link_options(fuzz_${t} PRIVATE -fsanitize=fuzzer,address,undefined)
  endforeach()
endif()

if(DACVOX_BUILD_TESTS)
  foreach(t ${DACVOX_FUZZ_TARGETS})
    add_executable(replay_${t} replay.c fuzz_${t}.c)
    dacvox_fuzz_link(replay_${t} ${t})
    set(dir ${t})
    if(t STREQUAL "vox_read")
      set(dir vox)
    endif()
    add_test(NAME replay_${t} COMMAND replay_${t} "${DACVOX_FUZZ_CORPUS}/${dir}")
    set_tests_properties(replay_${t} PROPERTIES TIMEOUT 300)
  endforeach()
endif()

# Writes the seeds of blob, build and cli: make_seeds tests/fuzz/corpus (not run by CTest; the
# seeds are committed so a format change shows up as a diff).
if(DACVOX_BUILD_TESTS)
  add_executable(make_seeds make_seeds.c)
  dacvox_fuzz_link(make_seeds seeds)
endif()
