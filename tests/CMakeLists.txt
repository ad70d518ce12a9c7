# One executable per concern: tests/test_<concern>.c. Exit 0 = pass, 77 = skipped
# (e.g. the shared corpus is absent), anything else = fail.
set(DACVOX_CORPUS_DIR "${PROJECT_SOURCE_DIR}/../shared/corpus" CACHE PATH "Shared .vox corpus (optional)")
file(GLOB DACVOX_TEST_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/test_*.c")
foreach(src ${DACVOX_TEST_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src} harness.c)
  target_link_libraries(${name} PRIVATE dacvox_internal)
  if(name MATCHES "^test_(cli|atomic)")
    target_link_libraries(${name} PRIVATE dacvox_cli)
  endif()
  if(name MATCHES "^test_gpu")
    if(TARGET dacvox_gpu)
      target_link_libraries(${name} PRIVATE dacvox_gpu)
    else()
      target_compile_definitions(${name} PRIVATE DACVOX_NO_GPU)
    endif()
  endif()
  target_compile_options(${name} PRIVATE ${DACVOX_WARNINGS})
  target_compile_definitions(${name} PRIVATE
    DACVOX_CORPUS_DIR="${DACVOX_CORPUS_DIR}"
    DACVOX_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
    DACVOX_TEST_TMP_DIR="${CMAKE_CURRENT_BINARY_DIR}/tmp"
    DACVOX_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 900)
endforeach()
file(MAKE_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}/tmp")

# test_headers: one generated file per public header, that header first (header_first.c.in).
file(GLOB DACVOX_PUBLIC_HEADERS CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/include/dacvox/*.h")
set(DV_HEADER_LIST "")
foreach(h ${DACVOX_PUBLIC_HEADERS})
  get_filename_component(DV_HEADER ${h} NAME_WE)
  configure_file(header_first.c.in "${CMAKE_CURRENT_BINARY_DIR}/headers/first_${DV_HEADER}.c" @ONLY)
  target_sources(test_headers PRIVATE "${CMAKE_CURRENT_BINARY_DIR}/headers/first_${DV_HEADER}.c")
  string(APPEND DV_HEADER_LIST " DV_H(${DV_HEADER})")
endforeach()
configure_file(test_headers_list.h.in "${CMAKE_CURRENT_BINARY_DIR}/headers/test_headers_list.h" @ONLY)
target_include_directories(test_headers PRIVATE "${CMAKE_CURRENT_BINARY_DIR}/headers")

# The GLSL include compiles to Vulkan SPIR-V in every specialisation (the GL tests use Mesa).
find_program(DACVOX_GLSLANG glslangValidator)
find_program(DACVOX_PYTHON3 python3)
if(DACVOX_GLSLANG AND DACVOX_PYTHON3 AND CMAKE_HOST_UNIX)
  add_test(NAME test_glsl_vulkan
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/glsl_vulkan.sh ${CMAKE_CURRENT_BINARY_DIR}/glsl-vulkan)
  set_tests_properties(test_glsl_vulkan PROPERTIES TIMEOUT 300)
  # and what RADV's register allocator makes of it (no GPU needed; skips without the driver)
  add_test(NAME test_radv_registers
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/radv_registers.sh ${CMAKE_CURRENT_BINARY_DIR}/radv-registers)
  set_tests_properties(test_radv_registers PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
endif()

# bench/cuda_trace_kernel.cu (the traversal's C copy as a CUDA kernel, built on the card
# machine) still compiles as C++ with CUDA's built-ins stubbed.
find_program(DACVOX_CXX NAMES c++ g++ clang++)
if(DACVOX_CXX AND CMAKE_HOST_UNIX)
  add_test(NAME test_cuda_trace_syntax COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cuda_trace_syntax.sh ${DACVOX_CXX})
endif()

# Optional peer: sdsl-lite's dac_vector, compared against our DAC in a C++ test.
if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/sdsl" )
  add_subdirectory(sdsl)
endif()

# The installed package (CMake config + pkg-config) and add_subdirectory work for a consumer.
# Not under sanitizers: the consumer is built without them.
if(DACVOX_INSTALL AND NOT DACVOX_SANITIZE AND CMAKE_HOST_UNIX)
  add_test(NAME test_package
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/package/run.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR}
            ${CMAKE_CURRENT_BINARY_DIR}/package-work)
  set_tests_properties(test_package PROPERTIES TIMEOUT 600)
endif()
