# tools/gpu: headless OpenGL 4.3 compute for the tests, the CLI (render --gpu), benchmarks and
# examples; not part of the core library. Built when the GL core headers and EGL or OSMesa are
# found, else the target does not exist (tests/test_gpu_* then skip) and the build goes on.
find_path(DACVOX_GL_INCLUDE_DIR GL/glcorearb.h)
find_path(DACVOX_EGL_INCLUDE_DIR EGL/egl.h)
find_library(DACVOX_EGL_LIBRARY EGL)
find_path(DACVOX_OSMESA_INCLUDE_DIR GL/osmesa.h)
find_library(DACVOX_OSMESA_LIBRARY OSMesa)

set(_have_egl OFF)
set(_have_osmesa OFF)
if(DACVOX_EGL_INCLUDE_DIR AND DACVOX_EGL_LIBRARY)
  set(_have_egl ON)
endif()
if(DACVOX_OSMESA_INCLUDE_DIR AND DACVOX_OSMESA_LIBRARY)
  set(_have_osmesa ON)
endif()
if(NOT DACVOX_GL_INCLUDE_DIR OR NOT (_have_egl OR _have_osmesa))
  message(STATUS "dacvox: tools/gpu not built (needs GL/glcorearb.h and EGL or OSMesa)")
  return()
endif()
message(STATUS "dacvox: tools/gpu with EGL ${_have_egl}, OSMesa ${_have_osmesa}")

# The traversal include, built into the library (dacvox_gpu_glsl_source) so that tools need
# no path to the source tree; regenerated whenever the include changes.
set(_glsl "${PROJECT_SOURCE_DIR}/glsl/dacvox.glsl")
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${_glsl}")
file(READ "${_glsl}" _hex HEX)
string(REGEX REPLACE "([0-9a-f][0-9a-f])" "0x\\1," DACVOX_GLSL_BYTES "${_hex}")
configure_file(gpu_glsl_source.c.in "${CMAKE_CURRENT_BINARY_DIR}/gpu_glsl_source.c" @ONLY)

add_library(dacvox_gpu STATIC gpu_context.c gpu_compute.c gpu_log.c gpu_spirv.c "${CMAKE_CURRENT_BINARY_DIR}/gpu_glsl_source.c")
target_include_directories(dacvox_gpu PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/include
  PRIVATE ${DACVOX_GL_INCLUDE_DIR})
target_compile_options(dacvox_gpu PRIVATE ${DACVOX_WARNINGS})
if(_have_egl)
  target_sources(dacvox_gpu PRIVATE gpu_egl.c)
  target_compile_definitions(dacvox_gpu PRIVATE DACVOX_GPU_HAVE_EGL)
  target_include_directories(dacvox_gpu PRIVATE ${DACVOX_EGL_INCLUDE_DIR})
  target_link_libraries(dacvox_gpu PUBLIC ${DACVOX_EGL_LIBRARY})
endif()
if(_have_osmesa)
  target_sources(dacvox_gpu PRIVATE gpu_osmesa.c)
  target_compile_definitions(dacvox_gpu PRIVATE DACVOX_GPU_HAVE_OSMESA)
  target_include_directories(dacvox_gpu PRIVATE ${DACVOX_OSMESA_INCLUDE_DIR})
  target_link_libraries(dacvox_gpu PUBLIC ${DACVOX_OSMESA_LIBRARY})
endif()
