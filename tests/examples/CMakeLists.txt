# Tests of the examples (added by examples/CMakeLists.txt): the GPU images of the headless
# example and of the viewer (under xvfb-run) against the CPU renderer, and the embed examples
# built against the installed package. Exit 77 = skipped (no GL context, no xvfb-run).
if(PNG_FOUND)
  add_executable(render_reference render_reference.c)
  target_link_libraries(render_reference PRIVATE dacvox_internal PNG::PNG)
  target_compile_options(render_reference PRIVATE ${DACVOX_WARNINGS})
endif()
set(_work "${CMAKE_CURRENT_BINARY_DIR}/work")
# With the CLI built, the images are also compared with `dacvox render`'s PNG of the same view.
set(_cli "")
if(TARGET dacvox_tool)
  set(_cli "$<TARGET_FILE:dacvox_tool>")
endif()
if(TARGET dacvox_headless AND TARGET render_reference)
  add_test(NAME test_examples_headless
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_headless.sh $<TARGET_FILE:dacvox_headless>
            $<TARGET_FILE:render_reference> ${_work}/headless ${_cli})
  set_tests_properties(test_examples_headless PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
endif()
if(TARGET dacvox_viewer AND TARGET render_reference)
  add_test(NAME test_examples_viewer
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_viewer.sh $<TARGET_FILE:dacvox_viewer>
            $<TARGET_FILE:render_reference> ${_work}/viewer ${_cli})
  set_tests_properties(test_examples_viewer PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
endif()
# The consumer builds use an uninstrumented compiler line: not under sanitizers.
if(DACVOX_INSTALL AND NOT DACVOX_SANITIZE AND CMAKE_HOST_UNIX)
  add_test(NAME test_examples_embed
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_embed.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR} ${_work}/embed)
  set_tests_properties(test_examples_embed PROPERTIES TIMEOUT 600)
endif()
