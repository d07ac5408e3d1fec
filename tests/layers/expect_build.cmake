# expect_build.cmake: configures and builds the layer fixture (tests/layers/CMakeLists.txt) in
# WORK_DIR with -DVARIANT=...; "none" must build, every other variant must fail the build with the
# layer check's error on the one offending include (file and line) and on nothing else.
#   cmake -DVARIANT=... -DSOURCE_DIR=... -DWORK_DIR=... -DGENERATOR=... -DCXX=... -P expect_build.cmake
cmake_minimum_required(VERSION 3.25)
file(REMOVE_RECURSE ${WORK_DIR})
execute_process(COMMAND ${CMAKE_COMMAND} -S ${SOURCE_DIR}/tests/layers -B ${WORK_DIR} -G ${GENERATOR}
                        -DCMAKE_CXX_COMPILER=${CXX} -DVARIANT=${VARIANT}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the fixture did not configure:\n${out}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --build ${WORK_DIR}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
set(root ${WORK_DIR}/src)
if(VARIANT STREQUAL "none")
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "the clean fixture did not build:\n${out}")
  endif()
  return()
elseif(VARIANT STREQUAL "upward")
  set(expect "${root}/low/low.cpp:3: error: '#include \"high/high.h\"': high is not a layer below low that low links: a .cpp of low may include low and no other layer")
elseif(VARIANT STREQUAL "header_private")
  set(expect "${root}/mid/mid.h:2: error: '#include \"low/low.h\"': layer mid links low PRIVATE, so only its .cpp files see it")
elseif(VARIANT STREQUAL "unlinked")
  set(expect "${root}/high/high.cpp:2: error: '#include \"low/low.h\"': low is not a layer below high that high links: a .cpp of high may include high and mid")
endif()
if(rc EQUAL 0)
  message(FATAL_ERROR "variant ${VARIANT}: the build succeeded; the layer check should have failed it:\n${out}")
endif()
string(FIND "${out}" "${expect}" at)
if(at LESS 0)
  message(FATAL_ERROR "variant ${VARIANT}: the build failed, but without the expected error\n  ${expect}\n${out}")
endif()
string(REGEX MATCHALL ": error: '#include" errors "${out}")
list(LENGTH errors n)
if(NOT n EQUAL 1)
  message(FATAL_ERROR "variant ${VARIANT}: ${n} layer errors, expected 1:\n${out}")
endif()
# Nothing of the offending layer was compiled: the check runs before its sources.
if(VARIANT STREQUAL "upward" AND EXISTS ${WORK_DIR}/librheo_low.a)
  message(FATAL_ERROR "variant upward: librheo_low.a was built despite the failed check")
endif()
message(STATUS "variant ${VARIANT}: failed as expected:\n${out}")
