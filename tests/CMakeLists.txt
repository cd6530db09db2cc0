find_package(GTest REQUIRED)
include(GoogleTest)
file(GLOB WAYMARK_UNIT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/robustness/*.cpp)
add_executable(waymark_tests ${WAYMARK_UNIT_TESTS})
waymark_unity(waymark_tests)
target_link_libraries(waymark_tests PRIVATE waymark_core GTest::gtest GTest::gtest_main)
target_include_directories(waymark_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(waymark_tests PRIVATE WAYMARK_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(waymark_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)

# The command line end to end: these run the binary, so they build after it (unit tests do not see it).
file(GLOB WAYMARK_CLI_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
add_executable(waymark_cli_tests ${WAYMARK_CLI_TESTS})
waymark_unity(waymark_cli_tests)
target_link_libraries(waymark_cli_tests PRIVATE waymark_core GTest::gtest GTest::gtest_main)
target_include_directories(waymark_cli_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(waymark_cli_tests PRIVATE WAYMARK_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                           WAYMARK_BINARY="$<TARGET_FILE:waymark>")
add_dependencies(waymark_cli_tests waymark)
gtest_discover_tests(waymark_cli_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)

# Issue 32: the exported Gazebo world read by libsdformat, the library Gazebo loads worlds with.
find_package(sdformat12 REQUIRED)
add_executable(waymark_sdf_tests readers/test_sdf_world.cpp)
target_link_libraries(waymark_sdf_tests PRIVATE waymark_core sdformat12::sdformat12 PkgConfig::APRILTAG GTest::gtest
                                                GTest::gtest_main)
target_include_directories(waymark_sdf_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(waymark_sdf_tests PRIVATE WAYMARK_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(waymark_sdf_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)

# Issue 19's corpus of hostile inputs through every subcommand: it runs the release binary some 600
# times, so the sanitizer passes leave it out (their unit tests cover the same loaders).
# Issue 45's round four (robustness/round_four) runs the binary the same way.
file(GLOB WAYMARK_ROUND_FOUR CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/robustness/round_four/*.cpp)
add_executable(waymark_robustness_tests robustness/corpus/test_corpus.cpp ${WAYMARK_ROUND_FOUR})
target_link_libraries(waymark_robustness_tests PRIVATE GTest::gtest GTest::gtest_main nlohmann_json::nlohmann_json)
target_include_directories(waymark_robustness_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(waymark_robustness_tests PRIVATE WAYMARK_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                           WAYMARK_BINARY="$<TARGET_FILE:waymark>")
add_dependencies(waymark_robustness_tests waymark)
gtest_discover_tests(waymark_robustness_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)

# The layer check itself: an upward include must fail it (cmake/check_layer.cmake).
add_test(NAME layer_check_rejects_an_upward_include
         COMMAND ${CMAKE_COMMAND} -DROOT=${CMAKE_CURRENT_SOURCE_DIR}/support/layer_fixture -DDIR=core/low
                 -DALLOWED=core/low -P ${CMAKE_SOURCE_DIR}/cmake/check_layer.cmake)
set_tests_properties(layer_check_rejects_an_upward_include PROPERTIES WILL_FAIL TRUE)
add_test(NAME layer_check_accepts_the_tree
         COMMAND ${CMAKE_COMMAND} -DROOT=${CMAKE_CURRENT_SOURCE_DIR}/support/layer_fixture -DDIR=core/low
                 -DALLOWED=core/low|core/high -P ${CMAKE_SOURCE_DIR}/cmake/check_layer.cmake)
# Every include form is checked: angle brackets, a relative path, a file in a subfolder, a quoted library
# header against FORBID; includes beside the file and of the standard library pass.
foreach(form angle relative sub ui)
  add_test(NAME layer_check_rejects_the_${form}_form
           COMMAND ${CMAKE_COMMAND} -DROOT=${CMAKE_CURRENT_SOURCE_DIR}/support/layer_fixture -DDIR=core/low_${form}
                   -DALLOWED=core/low_${form} -DFORBID=imgui|backends/ -P ${CMAKE_SOURCE_DIR}/cmake/check_layer.cmake)
  set_tests_properties(layer_check_rejects_the_${form}_form PROPERTIES WILL_FAIL TRUE)
endforeach()
# Issue 48 point 5: ".." and "./" inside a project path are resolved before the layer is read; .h and .inl
# files are read; the GL loaders and OpenGL ES count as the editor's (the core layers' own FORBID).
foreach(form dotdot dot h inl gles3 glad epoxy)
  add_test(NAME layer_check_rejects_the_${form}_form
           COMMAND ${CMAKE_COMMAND} -DROOT=${CMAKE_CURRENT_SOURCE_DIR}/support/layer_fixture -DDIR=core/low_${form}
                   -DALLOWED=core/low_${form} "-DFORBID=${WAYMARK_NO_UI}" -P ${CMAKE_SOURCE_DIR}/cmake/check_layer.cmake)
  set_tests_properties(layer_check_rejects_the_${form}_form PROPERTIES WILL_FAIL TRUE)
endforeach()
add_test(NAME layer_check_accepts_includes_beside_the_file
         COMMAND ${CMAKE_COMMAND} -DROOT=${CMAKE_CURRENT_SOURCE_DIR}/support/layer_fixture -DDIR=core/low_same
                 -DALLOWED=core/low_same -DFORBID=imgui|backends/ -P ${CMAKE_SOURCE_DIR}/cmake/check_layer.cmake)
# Issue 48 point 4 (its check): the README and docs name only files, subcommands and options that exist.
find_program(WAYMARK_PYTHON3 python3)
if(WAYMARK_PYTHON3)
  add_test(NAME docs_name_only_what_exists
           COMMAND ${WAYMARK_PYTHON3} ${CMAKE_SOURCE_DIR}/tools/check_docs.py ${CMAKE_SOURCE_DIR} $<TARGET_FILE:waymark>)
  # The check itself: a missing link, file, subcommand and option must fail it.
  add_test(NAME docs_check_rejects_what_does_not_exist
           COMMAND ${WAYMARK_PYTHON3} ${CMAKE_SOURCE_DIR}/tools/check_docs.py
                   ${CMAKE_CURRENT_SOURCE_DIR}/support/docs_fixture $<TARGET_FILE:waymark>)
  set_tests_properties(docs_check_rejects_what_does_not_exist PROPERTIES WILL_FAIL TRUE)
  # Issue 48 point 1 (its check): no product function over 80 lines without a comment saying why.
  add_test(NAME no_function_over_80_lines_without_why
           COMMAND ${WAYMARK_PYTHON3} ${CMAKE_SOURCE_DIR}/tools/long_functions.py ${CMAKE_SOURCE_DIR} --check)
  add_test(NAME long_functions_check_rejects_a_long_function
           COMMAND ${WAYMARK_PYTHON3} ${CMAKE_SOURCE_DIR}/tools/long_functions.py
                   ${CMAKE_CURRENT_SOURCE_DIR}/support/long_function_fixture --check)
  set_tests_properties(long_functions_check_rejects_a_long_function PROPERTIES WILL_FAIL TRUE)
endif()
# The table of docs/architecture.md is the build's layer order: neither can change without the other.
get_property(layer_table GLOBAL PROPERTY WAYMARK_LAYER_TABLE)
file(WRITE ${CMAKE_BINARY_DIR}/layer_table.txt "")
foreach(entry ${layer_table})
  file(APPEND ${CMAKE_BINARY_DIR}/layer_table.txt "${entry}\n")
endforeach()
add_test(NAME layer_table_of_the_architecture_doc_matches_the_build
         COMMAND ${CMAKE_COMMAND} -DDOC=${CMAKE_SOURCE_DIR}/docs/architecture.md -DTABLE=${CMAKE_BINARY_DIR}/layer_table.txt
                 -P ${CMAKE_SOURCE_DIR}/cmake/check_layer_doc.cmake)

# The tests of the threaded code alone, for ThreadSanitizer runs (packaging/sanitizers.sh).
add_executable(waymark_thread_tests unit/test_worker.cpp unit/test_tasks.cpp unit/test_montecarlo.cpp unit/test_placement.cpp
               unit/test_formation_optimizer.cpp support/thread_tests_main.cpp)
waymark_unity(waymark_thread_tests)
target_link_libraries(waymark_thread_tests PRIVATE waymark_session GTest::gtest)
target_include_directories(waymark_thread_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(waymark_thread_tests PRIVATE WAYMARK_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

if(WAYMARK_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  file(GLOB WAYMARK_BENCHES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench/*.cpp)
  foreach(src ${WAYMARK_BENCHES})
    get_filename_component(name ${src} NAME_WE)
    add_executable(${name} ${src})
    target_link_libraries(${name} PRIVATE waymark_core benchmark::benchmark)
    target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
    target_compile_definitions(${name} PRIVATE WAYMARK_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  endforeach()
endif()

# Editor tests (issue 7): the document and the headless UI, driven through ImGui's io over EGL; the real
# window under Xvfb; the editor benchmark.
# The editor's document (undo, edits, settings, autosave) alone: no GL, no ImGui.
if(WAYMARK_BUILD_UI)
  add_executable(waymark_document_tests document/test_document.cpp)
  target_link_libraries(waymark_document_tests PRIVATE waymark_ui_document GTest::gtest GTest::gtest_main)
  target_compile_definitions(waymark_document_tests PRIVATE WAYMARK_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  gtest_discover_tests(waymark_document_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
endif()
if(WAYMARK_BUILD_UI)
  file(GLOB WAYMARK_EDITOR_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/editor/*.cpp)
  add_executable(waymark_editor_tests ${WAYMARK_EDITOR_TESTS})
  waymark_unity(waymark_editor_tests)
  target_link_libraries(waymark_editor_tests PRIVATE waymark_ui GTest::gtest GTest::gtest_main)
  target_include_directories(waymark_editor_tests PRIVATE ${CMAKE_SOURCE_DIR} ${STB_INCLUDE_DIR})
  target_compile_definitions(waymark_editor_tests PRIVATE WAYMARK_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  gtest_discover_tests(waymark_editor_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
  add_test(NAME editor_xvfb_screenshot
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/editor/xvfb_screenshot.sh $<TARGET_FILE:waymark>
                   ${CMAKE_SOURCE_DIR}/projects/t1-figure-eight-range-bearing.json
                   ${CMAKE_CURRENT_BINARY_DIR}/editor_xvfb_screenshot.png)
  # One X server at a time: two 'xvfb-run -a' started together can pick the same display, and the first to end
  # takes the other's server down with it (the editor of the other test then dies with its window).
  set_tests_properties(editor_xvfb_screenshot PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 180 RESOURCE_LOCK xvfb)
  # Every key press counts under a real X server (xdotool bursts 10 ms apart), on a site whose frames are slow.
  add_test(NAME editor_xvfb_undo_burst
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/editor/xvfb_undo_burst.sh $<TARGET_FILE:waymark>
                   ${CMAKE_SOURCE_DIR}/projects/warehouse-60x40-nav350-amr.json
                   ${CMAKE_CURRENT_BINARY_DIR}/editor_xvfb_undo_burst)
  set_tests_properties(editor_xvfb_undo_burst PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 180 RESOURCE_LOCK xvfb)
  if(WAYMARK_BUILD_BENCHMARKS)
    add_executable(bench_editor ${CMAKE_CURRENT_SOURCE_DIR}/editor/bench/bench_editor.cpp)
    target_link_libraries(bench_editor PRIVATE waymark_ui benchmark::benchmark)
    target_include_directories(bench_editor PRIVATE ${CMAKE_SOURCE_DIR})
    target_compile_definitions(bench_editor PRIVATE WAYMARK_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  endif()
endif()

# Headless render tests and benchmarks: they need the GL renderer (waymark_ui) and an EGL driver (Mesa).
if(WAYMARK_BUILD_UI)
  file(GLOB WAYMARK_RENDER_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/render/*.cpp)
  if(WAYMARK_RENDER_TESTS)
    add_executable(waymark_render_tests ${WAYMARK_RENDER_TESTS})
    waymark_unity(waymark_render_tests)
    target_link_libraries(waymark_render_tests PRIVATE waymark_ui GTest::gtest GTest::gtest_main)
    target_include_directories(waymark_render_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
    target_compile_definitions(waymark_render_tests PRIVATE WAYMARK_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                               WAYMARK_BINARY="$<TARGET_FILE:waymark>")
    add_dependencies(waymark_render_tests waymark)
    gtest_discover_tests(waymark_render_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
  endif()
  if(WAYMARK_BUILD_BENCHMARKS)
    file(GLOB WAYMARK_RENDER_BENCHES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/render-bench/*.cpp)
    foreach(src ${WAYMARK_RENDER_BENCHES})
      get_filename_component(name ${src} NAME_WE)
      add_executable(${name} ${src})
      target_link_libraries(${name} PRIVATE waymark_ui benchmark::benchmark)
      target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
      target_compile_definitions(${name} PRIVATE WAYMARK_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
    endforeach()
  endif()
endif()
