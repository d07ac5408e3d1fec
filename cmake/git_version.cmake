# git_version.cmake: writes the version header (src/core/version.h.in) with the checkout's git
# revision, at every build (a custom target runs it), so that a binary built after new commits
# names its own revision in manifest.json, not the one of the last configure. "-dirty" marks
# uncommitted changes to tracked files. configure_file rewrites the header only when its text
# changes, so an unchanged revision rebuilds nothing.
#   cmake -DSOURCE_DIR=... -DOUT=... -DPROJECT_VERSION=... -P git_version.cmake
execute_process(COMMAND git rev-parse --short=12 HEAD
                WORKING_DIRECTORY ${SOURCE_DIR}
                OUTPUT_VARIABLE RHEO_GIT_REV OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT RHEO_GIT_REV)
  set(RHEO_GIT_REV "unknown")
else()
  execute_process(COMMAND git diff --quiet HEAD --
                  WORKING_DIRECTORY ${SOURCE_DIR} RESULT_VARIABLE RHEO_DIRTY ERROR_QUIET)
  if(RHEO_DIRTY EQUAL 1)
    string(APPEND RHEO_GIT_REV "-dirty")
  endif()
endif()
configure_file(${SOURCE_DIR}/src/core/version.h.in ${OUT} @ONLY)
