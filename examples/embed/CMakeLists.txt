# A host engine's build of libdacvox from an installed package:
#   cmake -S examples/embed -B build-embed -DCMAKE_PREFIX_PATH=/path/to/dacvox/prefix
# find_package(dacvox) gives the target dacvox::dacvox (headers, dacvox.hpp included) and
# dacvox_GLSL_DIR, where the traversal include the engine's shaders #include lives.
cmake_minimum_required(VERSION 3.16)
project(dacvox_embed C CXX)
find_package(dacvox 0.1 REQUIRED)

add_executable(embed_c embed.c)
target_link_libraries(embed_c PRIVATE dacvox::dacvox)
target_compile_definitions(embed_c PRIVATE DACVOX_GLSL_DIR="${dacvox_GLSL_DIR}")
set_target_properties(embed_c PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON)

add_executable(embed_cpp embed.cpp)
target_link_libraries(embed_cpp PRIVATE dacvox::dacvox)
target_compile_definitions(embed_cpp PRIVATE DACVOX_GLSL_DIR="${dacvox_GLSL_DIR}")
set_target_properties(embed_cpp PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON)
