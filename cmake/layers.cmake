# The layers of docs/architecture.md, one static library each. A layer links the layers it names in DEPS,
# and its build checks (cmake/check_layer.cmake) that every project include of its files names its own
# folder or one below it: an upward include fails the build, not just the review.
set(WAYMARK_LAYER_CHECK ${CMAKE_CURRENT_LIST_DIR}/check_layer.cmake)

# With WAYMARK_UNITY a library compiles its files in batches (one parse of Eigen and nlohmann-json per
# batch instead of per file): quicker clean builds, as in CI's three of them.
function(waymark_unity target)
  if(WAYMARK_UNITY)
    set_target_properties(${target} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8)
  endif()
endfunction()

# waymark_layer(<name> DIR <folder> [DEPS <layer>...] [LIBS <target>...] [FORBID <regex>])
# FORBID: system includes the layer must not use (e.g. ImGui or GL in an ImGui-free layer).
function(waymark_layer name)
  cmake_parse_arguments(L "" "DIR;FORBID" "DEPS;LIBS" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/${L_DIR}/*.cpp)
  file(GLOB headers CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/${L_DIR}/*.hpp)
  if(sources)
    add_library(waymark_${name} STATIC ${sources})
    waymark_unity(waymark_${name})
    set(scope PUBLIC)
  else()
    add_library(waymark_${name} INTERFACE)
    set(scope INTERFACE)
  endif()
  target_include_directories(waymark_${name} ${scope} ${CMAKE_SOURCE_DIR})
  set(allowed ${L_DIR})
  set(linked)
  foreach(dep ${L_DEPS})
    if(NOT TARGET waymark_${dep})
      message(FATAL_ERROR "layer ${name}: DEPS names ${dep}, which is not a layer defined before it")
    endif()
    get_property(below GLOBAL PROPERTY WAYMARK_LAYER_ALLOWED_${dep})
    list(APPEND allowed ${below})
    list(APPEND linked waymark_${dep})
  endforeach()
  list(REMOVE_DUPLICATES allowed)
  set_property(GLOBAL PROPERTY WAYMARK_LAYER_ALLOWED_${name} ${allowed})
  target_link_libraries(waymark_${name} ${scope} ${linked} ${L_LIBS})

  string(REPLACE ";" "|" allowed_arg "${allowed}")
  # For the table test (cmake/check_layer_doc.cmake): each layer's folder and what it may include.
  set_property(GLOBAL APPEND PROPERTY WAYMARK_LAYER_TABLE "${L_DIR}=${allowed_arg}")
  # The check reads every file below the folder, subfolders too, so a change to any of them reruns it.
  file(GLOB_RECURSE checked CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/${L_DIR}/*.cpp ${CMAKE_SOURCE_DIR}/${L_DIR}/*.hpp)
  set(stamp ${CMAKE_CURRENT_BINARY_DIR}/layer_${name}.checked)
  add_custom_command(OUTPUT ${stamp}
    COMMAND ${CMAKE_COMMAND} -DROOT=${CMAKE_SOURCE_DIR} -DDIR=${L_DIR} -DALLOWED=${allowed_arg}
            -DFORBID=${L_FORBID} -DSTAMP=${stamp} -P ${WAYMARK_LAYER_CHECK}
    DEPENDS ${checked} ${WAYMARK_LAYER_CHECK}
    COMMENT "Checking the includes of ${L_DIR} against its layer" VERBATIM)
  add_custom_target(waymark_${name}_layer_check DEPENDS ${stamp})
  add_dependencies(waymark_${name} waymark_${name}_layer_check)
endfunction()

# The headers no core layer may include: the editor's toolkit and every way to reach OpenGL (loaders too).
set(WAYMARK_NO_UI "imgui|backends/|GLFW/|GL/|GLES/|GLES2/|GLES3/|EGL/|KHR/|glad/|epoxy/")
