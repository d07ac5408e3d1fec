# check_layer_includes.cmake: fails the build of a layer whose files include a directory of src/
# they may not see (cmake/layers.cmake says which they may).
#   cmake -DLIST_FILE=build/layers/NAME.cmake -DSTAMP=build/layers/NAME.checked -P check_layer_includes.cmake
# LIST_FILE sets LAYER, LAYER_ROOT, LAYER_FILES, ALL_DIRS, LINKS_PUBLIC, LINKS_PRIVATE, SEEN_BY_H,
# SEEN_BY_CPP. On success STAMP is touched; on a violation every offending include is printed as
# FILE:LINE: error: ... and the script fails.
cmake_minimum_required(VERSION 3.25)  # policies of this CMake (IN_LIST) in script mode
include(${LIST_FILE})
file(REMOVE ${STAMP})

set(include_re "^[ \t]*#[ \t]*include[ \t]*[<\"]([A-Za-z0-9_]+)/[^\">]*[\">]")
set(errors 0)
foreach(f IN LISTS LAYER_FILES)
  # Fast path: the include lines only (no line numbers).
  file(STRINGS ${f} includes REGEX "${include_re}")
  if(f MATCHES "\\.cpp$")
    set(seen ${SEEN_BY_CPP})
    set(kind "a .cpp")
  else()
    set(seen ${SEEN_BY_H})
    set(kind "a header")
  endif()
  list(JOIN seen " " seen_text)
  if(seen_text STREQUAL "")
    set(seen_text "no other layer")
  endif()
  set(bad "")
  foreach(line IN LISTS includes)
    string(REGEX MATCH "${include_re}" m "${line}")
    set(dir ${CMAKE_MATCH_1})
    if(dir STREQUAL LAYER OR NOT dir IN_LIST ALL_DIRS OR dir IN_LIST seen)
      continue()
    endif()
    list(APPEND bad ${dir})
  endforeach()
  if(bad STREQUAL "")
    continue()
  endif()
  # Slow path, only for a file with a violation: find the lines. Characters that CMake's lists
  # treat specially are replaced first so that one list element is one line.
  file(READ ${f} text)
  string(REPLACE ";" "," text "${text}")
  string(REPLACE "\\" "/" text "${text}")
  string(REPLACE "[" "(" text "${text}")
  string(REPLACE "]" ")" text "${text}")
  string(REPLACE "\n" ";" lines "${text}")
  set(n 0)
  foreach(line IN LISTS lines)
    math(EXPR n "${n} + 1")
    if(NOT line MATCHES "${include_re}")
      continue()
    endif()
    set(dir ${CMAKE_MATCH_1})
    if(NOT dir IN_LIST bad)
      continue()
    endif()
    string(STRIP "${line}" shown)
    if(dir IN_LIST SEEN_BY_CPP)
      set(why "layer ${LAYER} links ${dir} PRIVATE, so only its .cpp files see it: link it PUBLIC "
              "or include it in a .cpp")
    else()
      set(why "${dir} is not a layer below ${LAYER} that ${LAYER} links: ${kind} of ${LAYER} may include "
              "${LAYER} and ${seen_text}")
    endif()
    string(CONCAT why ${why})  # the two parts above
    message("${f}:${n}: error: '${shown}': ${why} (cmake/layers.cmake, docs/architecture.md)")
    math(EXPR errors "${errors} + 1")
  endforeach()
endforeach()

if(errors GREATER 0)
  message(FATAL_ERROR "layer ${LAYER}: ${errors} include(s) of a layer it may not see")
endif()
file(TOUCH ${STAMP})
