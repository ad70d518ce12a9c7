# Optional comparison with sdsl-lite's dac_vector (C++, e.g. Debian's libsdsl-dev).
# Skipped quietly when there is no C++ compiler or no sdsl headers and library.
include(CheckLanguage)
check_language(CXX)
if(NOT CMAKE_CXX_COMPILER)
  return()
endif()
enable_language(CXX)
find_path(DACVOX_SDSL_INCLUDE_DIR sdsl/dac_vector.hpp)
find_library(DACVOX_SDSL_LIBRARY sdsl)
if(NOT DACVOX_SDSL_INCLUDE_DIR OR NOT DACVOX_SDSL_LIBRARY)
  return()
endif()

add_executable(test_sdsl_dac test_sdsl_dac.cpp ../harness.c)
set_target_properties(test_sdsl_dac PROPERTIES CXX_STANDARD 11 CXX_STANDARD_REQUIRED ON)
target_include_directories(test_sdsl_dac PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/.. ${DACVOX_SDSL_INCLUDE_DIR})
target_link_libraries(test_sdsl_dac PRIVATE dacvox_internal ${DACVOX_SDSL_LIBRARY})
target_compile_definitions(test_sdsl_dac PRIVATE
  DACVOX_CORPUS_DIR="${DACVOX_CORPUS_DIR}" DACVOX_TEST_TMP_DIR="${CMAKE_CURRENT_BINARY_DIR}/../tmp")
add_test(NAME test_sdsl_dac COMMAND test_sdsl_dac)
set_tests_properties(test_sdsl_dac PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 900)
