# The core: C99, libc only. Every .c file here is one module with one job.
file(GLOB DACVOX_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.c")

# Compiled once; linked into the public library and into a static library for the tests,
# which also exercise internal modules (DAC, rank directory, builder) directly.
add_library(dacvox_objects OBJECT ${DACVOX_SOURCES})
target_include_directories(dacvox_objects
  PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(dacvox_objects PRIVATE ${DACVOX_WARNINGS})
# The CPU traversal rounds as the GPU's does (hits bit-equal, test_gpu_traverse): no fused
# multiply-adds, whatever -march or -std the CFLAGS carry.
target_compile_options(dacvox_objects PRIVATE $<$<C_COMPILER_ID:GNU,Clang>:-ffp-contract=off>)
target_compile_definitions(dacvox_objects PRIVATE DACVOX_BUILDING)
set_target_properties(dacvox_objects PROPERTIES POSITION_INDEPENDENT_CODE ON)

find_library(DACVOX_LIBM m)

add_library(dacvox $<TARGET_OBJECTS:dacvox_objects>)
add_library(dacvox::dacvox ALIAS dacvox)
target_include_directories(dacvox
  PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
if(NOT BUILD_SHARED_LIBS)
  target_compile_definitions(dacvox PUBLIC DACVOX_STATIC)
endif()
if(DACVOX_LIBM)
  target_link_libraries(dacvox PRIVATE m)
endif()
set_target_properties(dacvox PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}
  EXPORT_NAME dacvox)
# A shared library on ELF exports dacvox_* alone (dacvox.map says why).
get_target_property(DACVOX_LIBRARY_TYPE dacvox TYPE)
if(DACVOX_LIBRARY_TYPE STREQUAL "SHARED_LIBRARY" AND NOT APPLE AND NOT WIN32)
  target_link_options(dacvox PRIVATE "LINKER:--version-script=${CMAKE_CURRENT_SOURCE_DIR}/dacvox.map")
  set_target_properties(dacvox PROPERTIES LINK_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/dacvox.map")
endif()

# Internal static library: public API + internal headers (tests, CLI, fuzzers, benchmarks).
add_library(dacvox_internal STATIC $<TARGET_OBJECTS:dacvox_objects>)
target_include_directories(dacvox_internal PUBLIC ${PROJECT_SOURCE_DIR}/include ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(dacvox_internal PUBLIC DACVOX_STATIC)
if(DACVOX_LIBM)
  target_link_libraries(dacvox_internal PUBLIC m)
endif()

if(DACVOX_INSTALL)
  install(TARGETS dacvox EXPORT dacvoxTargets
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
    RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
