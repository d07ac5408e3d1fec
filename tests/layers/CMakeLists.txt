# tests/layers: a fixture project for the layer check (cmake/layers.cmake), three layers
#   low  <-  mid (links low PRIVATE)  <-  high (links mid PUBLIC)
# whose sources are written at configure time, clean or with one violation (-DVARIANT=...):
#   none            every include allowed: the build succeeds
#   upward          low/low.cpp includes "high/high.h": a higher layer
#   header_private  mid/mid.h includes "low/low.h", which mid links PRIVATE only
#   unlinked        high/high.cpp includes "low/low.h": high links mid PUBLIC, which links low
#                   PRIVATE, so high does not see low
# tests/layers/expect_build.cmake builds it and checks the outcome.
cmake_minimum_required(VERSION 3.25)
project(rheo_layers_fixture LANGUAGES CXX)
if(NOT DEFINED VARIANT)
  set(VARIANT none)
endif()

set(RHEO_LAYER_ROOT ${CMAKE_BINARY_DIR}/src)
set(low_cpp "#include \"low/low.h\"\nint low() { return 1; }\n")
set(mid_h "#pragma once\nint mid();\n")
set(high_cpp "#include \"high/high.h\"\n#include \"mid/mid.h\"\nint high() { return mid() + 1; }\n")
if(VARIANT STREQUAL "upward")
  set(low_cpp "#include \"low/low.h\"\n\n#include \"high/high.h\"\nint low() { return 1; }\n")
elseif(VARIANT STREQUAL "header_private")
  set(mid_h "#pragma once\n#include \"low/low.h\"\nint mid();\n")
elseif(VARIANT STREQUAL "unlinked")
  set(high_cpp "#include \"high/high.h\"\n#include \"low/low.h\"\n#include \"mid/mid.h\"\nint high() { return mid() + 1; }\n")
elseif(NOT VARIANT STREQUAL "none")
  message(FATAL_ERROR "unknown VARIANT ${VARIANT}")
endif()
file(WRITE ${RHEO_LAYER_ROOT}/low/low.h "#pragma once\nint low();\n")
file(WRITE ${RHEO_LAYER_ROOT}/low/low.cpp "${low_cpp}")
file(WRITE ${RHEO_LAYER_ROOT}/mid/mid.h "${mid_h}")
file(WRITE ${RHEO_LAYER_ROOT}/mid/mid.cpp "#include \"mid/mid.h\"\n#include \"low/low.h\"\nint mid() { return low() + 1; }\n")
file(WRITE ${RHEO_LAYER_ROOT}/high/high.h "#pragma once\n#include \"mid/mid.h\"\nint high();\n")
file(WRITE ${RHEO_LAYER_ROOT}/high/high.cpp "${high_cpp}")

include(${CMAKE_CURRENT_LIST_DIR}/../../cmake/layers.cmake)
rheo_layer(low)
rheo_layer(mid PRIVATE low)
rheo_layer(high PUBLIC mid)
rheo_layers_cover_src()
