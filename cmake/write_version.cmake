# Writes the code version (git describe) into the generated version header.
# Runs at every build (not only at configure time), and configure_file rewrites
# the header only when its text changes, so nothing recompiles needlessly.
#   cmake -DSOURCE_DIR=... -DINPUT=... -DOUTPUT=... -DPROJECT_VERSION=... -P write_version.cmake
execute_process(COMMAND git describe --always --dirty --tags
                WORKING_DIRECTORY ${SOURCE_DIR}
                OUTPUT_VARIABLE DUSTSIM_GIT_VERSION OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT DUSTSIM_GIT_VERSION)
  set(DUSTSIM_GIT_VERSION "unknown")
endif()
configure_file(${INPUT} ${OUTPUT} @ONLY)
