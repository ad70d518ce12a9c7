# Examples for engine developers (DACVOX_BUILD_EXAMPLES=ON):
#   headless/  C99: EGL surfaceless (else OSMesa) compute render of a blob into a PNG
#   viewer/    C++17: GLFW + GLM + libepoxy interactive viewer (needs internal headers for the
#              SVDAG32 baseline, so it links dacvox_internal)
#   embed/     minimal host-engine integrations built against an installed package (by the tests)
# Each example is skipped with a message when its libraries are missing.
find_package(PNG)
find_package(PkgConfig)
find_path(DACVOX_EX_EGL_INCLUDE EGL/egl.h)
find_path(DACVOX_EX_GL_INCLUDE GL/glcorearb.h)
find_path(DACVOX_EX_OSMESA_INCLUDE GL/osmesa.h)
find_library(DACVOX_EX_EGL EGL)
find_library(DACVOX_EX_OSMESA OSMesa)
find_library(DACVOX_EX_LIBM m)
set(DACVOX_GLSL_FILE "${PROJECT_SOURCE_DIR}/glsl/dacvox.glsl")

if(PNG_FOUND AND DACVOX_EX_EGL_INCLUDE AND DACVOX_EX_GL_INCLUDE AND DACVOX_EX_OSMESA_INCLUDE AND DACVOX_EX_EGL
   AND DACVOX_EX_OSMESA)
  add_executable(dacvox_headless headless/headless.c)
  target_link_libraries(dacvox_headless PRIVATE dacvox PNG::PNG ${DACVOX_EX_EGL} ${DACVOX_EX_OSMESA})
  if(DACVOX_EX_LIBM)
    target_link_libraries(dacvox_headless PRIVATE ${DACVOX_EX_LIBM})
  endif()
  target_compile_options(dacvox_headless PRIVATE ${DACVOX_WARNINGS})
  target_compile_definitions(dacvox_headless PRIVATE DACVOX_GLSL_FILE="${DACVOX_GLSL_FILE}")
else()
  message(STATUS "dacvox: examples/headless not built (needs libpng, EGL, OSMesa and GL/glcorearb.h)")
endif()

set(_viewer_deps OFF)
if(PNG_FOUND AND PKG_CONFIG_FOUND)
  find_package(glfw3 CONFIG QUIET)
  pkg_check_modules(DACVOX_EPOXY QUIET IMPORTED_TARGET epoxy)
  find_path(DACVOX_EX_GLM_INCLUDE glm/glm.hpp)
  if(TARGET glfw AND DACVOX_EPOXY_FOUND AND DACVOX_EX_GLM_INCLUDE)
    set(_viewer_deps ON)
  endif()
endif()
if(_viewer_deps)
  enable_language(CXX)
  add_executable(dacvox_viewer viewer/main.cpp viewer/scene.cpp viewer/camera.cpp viewer/renderer.cpp
    viewer/png_write.cpp viewer/baseline_bridge.c)
  set_target_properties(dacvox_viewer PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF)
  target_include_directories(dacvox_viewer PRIVATE ${PROJECT_SOURCE_DIR}/bindings/cpp ${DACVOX_EX_GLM_INCLUDE})
  target_link_libraries(dacvox_viewer PRIVATE dacvox_internal glfw PkgConfig::DACVOX_EPOXY PNG::PNG)
  target_compile_definitions(dacvox_viewer PRIVATE DACVOX_GLSL_FILE="${DACVOX_GLSL_FILE}")
  if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    target_compile_options(dacvox_viewer PRIVATE
      $<$<COMPILE_LANGUAGE:CXX>:-Wall -Wextra -Wpedantic -Wshadow $<$<BOOL:${DACVOX_WERROR}>:-Werror>>
      $<$<COMPILE_LANGUAGE:C>:${DACVOX_WARNINGS}>)
  endif()
else()
  message(STATUS "dacvox: examples/viewer not built (needs GLFW 3, GLM, libepoxy, libpng)")
endif()

if(DACVOX_BUILD_TESTS)
  add_subdirectory(${PROJECT_SOURCE_DIR}/tests/examples ${CMAKE_CURRENT_BINARY_DIR}/tests)
endif()
