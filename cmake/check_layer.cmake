# Fails when a file of layer DIR (any depth below it) includes a project header outside ALLOWED
# ("|"-separated folders), or a header matching FORBID. Run by the build for each layer
# (cmake/layers.cmake), and by tests.
#   cmake -DROOT=<source dir> -DDIR=core/placement -DALLOWED="core/placement|core/base" [-DFORBID=regex]
#         [-DSTAMP=file] -P check_layer.cmake
# Every include form counts: "core/x/y.hpp" and <core/x/y.hpp> name a project header by its path from the
# root, after "./" and ".." in it are resolved; a quoted path that exists beside the including file ("y.hpp", "../x/y.hpp") is resolved to its
# folder; any other include is a library's, checked against FORBID whether quoted ("imgui.h") or not.
string(REPLACE "|" ";" allowed "${ALLOWED}")
# Every C++ source and header form, inline definition files included.
file(GLOB_RECURSE files ${ROOT}/${DIR}/*.cpp ${ROOT}/${DIR}/*.cc ${ROOT}/${DIR}/*.cxx ${ROOT}/${DIR}/*.hpp
     ${ROOT}/${DIR}/*.h ${ROOT}/${DIR}/*.hh ${ROOT}/${DIR}/*.hxx ${ROOT}/${DIR}/*.inl ${ROOT}/${DIR}/*.ipp)
set(errors 0)

# The layer folder a path from the root lies in: core/x and ui/x, else its first component.
function(layer_of path out)
  if(path MATCHES "^((core|ui)/[^/]+)/")
    set(${out} "${CMAKE_MATCH_1}" PARENT_SCOPE)
  elseif(path MATCHES "^([^/]+)/")
    set(${out} "${CMAKE_MATCH_1}" PARENT_SCOPE)
  else()
    set(${out} "" PARENT_SCOPE)
  endif()
endfunction()

foreach(f ${files})
  file(STRINGS ${f} includes REGEX "^[ \t]*#[ \t]*include[ \t]*[<\"]")
  file(RELATIVE_PATH rel ${ROOT} ${f})
  get_filename_component(here ${f} DIRECTORY)
  foreach(line ${includes})
    if(NOT line MATCHES "#[ \t]*include[ \t]*([<\"])([^>\"]+)[>\"]")
      continue()
    endif()
    set(quote "${CMAKE_MATCH_1}")
    set(target "${CMAKE_MATCH_2}")
    # "./" and ".." resolved first: <core/base/../../ui/x.hpp> is ui/x.hpp, <./ui/x.hpp> too.
    cmake_path(SET normal NORMALIZE "${target}")
    set(project_path "")
    if(normal MATCHES "^(core|ui|app|tests)/")
      set(project_path "${normal}")
    elseif(quote STREQUAL "\"" AND EXISTS "${here}/${target}")
      get_filename_component(resolved "${here}/${target}" ABSOLUTE)
      file(RELATIVE_PATH project_path ${ROOT} ${resolved})
    endif()
    if(project_path)
      layer_of("${project_path}" layer)
      list(FIND allowed "${layer}" found)
      if(found EQUAL -1)
        message(SEND_ERROR "${rel}: '${line}' reaches ${layer}, which is not below ${DIR}. "
                           "${DIR} may include: ${allowed} (docs/architecture.md)")
        math(EXPR errors "${errors} + 1")
      endif()
    elseif(FORBID AND normal MATCHES "^(${FORBID})")
      message(SEND_ERROR "${rel}: '${line}': ${DIR} must not include ${target} (docs/architecture.md)")
      math(EXPR errors "${errors} + 1")
    endif()
  endforeach()
endforeach()
if(errors GREATER 0)
  message(FATAL_ERROR "${DIR}: ${errors} include(s) against the layer order")
endif()
if(STAMP)
  file(TOUCH ${STAMP})
endif()
