# layers.cmake: the directories of src/ as one library per layer, and the build-time check that
# keeps their includes pointing down (docs/architecture.md "Layers").
#
#   rheo_layer(NAME [INTERFACE] [PUBLIC layer...] [PRIVATE layer...] [EXCLUDE file.cpp...])
#
# makes src/NAME/ the library rheo_NAME (STATIC from its .cpp files but the EXCLUDEd ones;
# INTERFACE for a header-only layer) linking rheo_<layer> of the layers named, PUBLIC or PRIVATE
# as CMake means it: PUBLIC where the layer's headers include that layer, PRIVATE where only its
# .cpp files do. The include directory is src/ for every layer, so the compiler alone would let
# any file include any header; what keeps the graph one-way is:
#   - a layer links only layers declared before it (a configure error otherwise), so the link
#     graph has no cycle and the order of the rheo_layer() calls is the layer order;
#   - every directory of src/ is a layer (rheo_layers_cover_src());
#   - before rheo_NAME compiles, cmake/check_layer_includes.cmake reads every .h and .cpp of
#     src/NAME/ and fails the build on an `#include "X/..."` of a directory X of src/ that the
#     file may not see. A .cpp sees its own layer, the layers it links and, transitively, what
#     those link PUBLIC (CMake's usage requirements); a header sees its own layer and its PUBLIC
#     layers with their PUBLIC closure. An include of a higher layer is always an error: a
#     higher layer cannot be linked.
# RHEO_LAYER_ROOT (default: the project's src/) is where the layer directories are; the test
# fixture tests/layers/ sets its own.

if(NOT DEFINED RHEO_LAYER_ROOT)
  set(RHEO_LAYER_ROOT ${CMAKE_SOURCE_DIR}/src)
endif()
set(RHEO_LAYER_CHECKER ${CMAKE_CURRENT_LIST_DIR}/check_layer_includes.cmake)
set_property(GLOBAL PROPERTY RHEO_LAYERS "")

function(rheo_layer name)
  cmake_parse_arguments(PARSE_ARGV 1 L "INTERFACE" "" "PUBLIC;PRIVATE;EXCLUDE")
  if(L_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "rheo_layer(${name}): unexpected arguments ${L_UNPARSED_ARGUMENTS}")
  endif()
  get_property(declared GLOBAL PROPERTY RHEO_LAYERS)
  if(name IN_LIST declared)
    message(FATAL_ERROR "rheo_layer(${name}): declared twice")
  endif()
  set(dir ${RHEO_LAYER_ROOT}/${name})
  if(NOT IS_DIRECTORY ${dir})
    message(FATAL_ERROR "rheo_layer(${name}): no directory ${dir}")
  endif()
  foreach(dep IN LISTS L_PUBLIC L_PRIVATE)
    if(NOT dep IN_LIST declared)
      message(FATAL_ERROR "rheo_layer(${name}) links '${dep}', which is not a layer declared before it: "
                          "a layer links only the layers below it (declared: ${declared})")
    endif()
  endforeach()
  if(L_INTERFACE AND L_PRIVATE)
    message(FATAL_ERROR "rheo_layer(${name}): a header-only layer has no PRIVATE links")
  endif()

  # What the layer's headers and .cpp files may include.
  set(seen_by_h "")
  foreach(dep IN LISTS L_PUBLIC)
    get_property(closure GLOBAL PROPERTY RHEO_LAYER_PUBLIC_CLOSURE_${dep})
    list(APPEND seen_by_h ${dep} ${closure})
  endforeach()
  list(REMOVE_DUPLICATES seen_by_h)
  set(seen_by_cpp ${seen_by_h})
  foreach(dep IN LISTS L_PRIVATE)
    get_property(closure GLOBAL PROPERTY RHEO_LAYER_PUBLIC_CLOSURE_${dep})
    list(APPEND seen_by_cpp ${dep} ${closure})
  endforeach()
  list(REMOVE_DUPLICATES seen_by_cpp)
  set_property(GLOBAL PROPERTY RHEO_LAYER_PUBLIC_CLOSURE_${name} ${seen_by_h})
  set_property(GLOBAL APPEND PROPERTY RHEO_LAYERS ${name})

  file(GLOB_RECURSE files CONFIGURE_DEPENDS ${dir}/*.h ${dir}/*.cpp)
  list(SORT files)
  set(sources ${files})
  list(FILTER sources INCLUDE REGEX "\\.cpp$")
  foreach(ex IN LISTS L_EXCLUDE)
    list(REMOVE_ITEM sources ${dir}/${ex})
  endforeach()

  set(target rheo_${name})
  list(TRANSFORM L_PUBLIC PREPEND rheo_ OUTPUT_VARIABLE public_targets)
  list(TRANSFORM L_PRIVATE PREPEND rheo_ OUTPUT_VARIABLE private_targets)
  if(L_INTERFACE)
    add_library(${target} INTERFACE)
    target_include_directories(${target} INTERFACE ${RHEO_LAYER_ROOT})
    target_link_libraries(${target} INTERFACE ${public_targets})
  else()
    add_library(${target} STATIC ${sources})
    target_include_directories(${target} PUBLIC ${RHEO_LAYER_ROOT})
    target_link_libraries(${target} PUBLIC ${public_targets} PRIVATE ${private_targets})
  endif()

  # The include check, run whenever a file of the layer (or the layer's links) changes.
  file(GLOB layer_dirs LIST_DIRECTORIES true RELATIVE ${RHEO_LAYER_ROOT} ${RHEO_LAYER_ROOT}/*)
  set(all_dirs "")
  foreach(d IN LISTS layer_dirs)
    if(IS_DIRECTORY ${RHEO_LAYER_ROOT}/${d})
      list(APPEND all_dirs ${d})
    endif()
  endforeach()
  set(list_file ${CMAKE_BINARY_DIR}/layers/${name}.cmake)
  set(stamp ${CMAKE_BINARY_DIR}/layers/${name}.checked)
  file(CONFIGURE OUTPUT ${list_file} @ONLY CONTENT
       "set(LAYER \"${name}\")\nset(LAYER_ROOT \"${RHEO_LAYER_ROOT}\")\nset(LAYER_FILES \"${files}\")\n\
set(ALL_DIRS \"${all_dirs}\")\nset(LINKS_PUBLIC \"${L_PUBLIC}\")\nset(LINKS_PRIVATE \"${L_PRIVATE}\")\n\
set(SEEN_BY_H \"${seen_by_h}\")\nset(SEEN_BY_CPP \"${seen_by_cpp}\")\n")
  add_custom_command(OUTPUT ${stamp}
                     COMMAND ${CMAKE_COMMAND} -DLIST_FILE=${list_file} -DSTAMP=${stamp} -P ${RHEO_LAYER_CHECKER}
                     DEPENDS ${files} ${list_file} ${RHEO_LAYER_CHECKER}
                     COMMENT "layer ${name}: includes only layers below it" VERBATIM)
  add_custom_target(${target}_includes DEPENDS ${stamp})
  add_dependencies(${target} ${target}_includes)
endfunction()

# Every directory of RHEO_LAYER_ROOT must be a layer (a new directory is not silently left out
# of the build and of the check).
function(rheo_layers_cover_src)
  get_property(declared GLOBAL PROPERTY RHEO_LAYERS)
  file(GLOB entries LIST_DIRECTORIES true RELATIVE ${RHEO_LAYER_ROOT} ${RHEO_LAYER_ROOT}/*)
  foreach(d IN LISTS entries)
    if(IS_DIRECTORY ${RHEO_LAYER_ROOT}/${d} AND NOT d IN_LIST declared)
      message(FATAL_ERROR "${RHEO_LAYER_ROOT}/${d}/ is in no layer: add rheo_layer(${d} ...) at its place "
                          "in the layer order (CMakeLists.txt, docs/architecture.md)")
    endif()
  endforeach()
endfunction()
