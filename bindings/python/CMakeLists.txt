# The Python extension _dacvox (pybind11), linked with the static core. Built by
# scikit-build-core from the repository's pyproject.toml (`pip install .`), or by any CMake
# build with -DDACVOX_BUILD_PYTHON=ON.
enable_language(CXX)
set(CMAKE_CXX_STANDARD 14)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

find_package(Python 3.8 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 CONFIG REQUIRED)

pybind11_add_module(_dacvox MODULE src/module.cpp)
target_link_libraries(_dacvox PRIVATE dacvox)
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(_dacvox PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion
                         $<$<BOOL:${DACVOX_WERROR}>:-Werror>)
endif()

if(SKBUILD)
  # Wheel layout: the package's pure-Python files come from wheel.packages; the extension, the
  # GLSL include and the public headers go beside them (dacvox.get_glsl_dir(), get_include()).
  install(TARGETS _dacvox LIBRARY DESTINATION dacvox)
  install(DIRECTORY "${PROJECT_SOURCE_DIR}/glsl/" DESTINATION dacvox/glsl FILES_MATCHING PATTERN "*.glsl"
          PATTERN "*.md")
  install(DIRECTORY "${PROJECT_SOURCE_DIR}/include/" DESTINATION dacvox/include)
endif()
