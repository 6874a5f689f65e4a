# Runs one gqmesh command line and checks how it ends. Usage (from add_test):
#   cmake -DEXE=<gqmesh> -DARGS=<a|b|...> -DEXPECT_EXIT=<n> [-DSTDIN=<file>]
#         [-DSTDOUT_MATCHES=<regex>] [-DSTDERR_MATCHES=<regex>] [-DSTDERR_EMPTY=ON] -P run_cli.cmake
# ARGS is '|'-separated so that it survives add_test's own list splitting. A crash (a signal instead of
# an exit status) never equals EXPECT_EXIT, so it fails the test.
string(REPLACE "|" ";" args "${ARGS}")
set(input_option)
if(DEFINED STDIN)
  set(input_option INPUT_FILE "${STDIN}")
endif()
execute_process(COMMAND "${EXE}" ${args} ${input_option}
                RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 60)

set(problems)
if(NOT status STREQUAL "${EXPECT_EXIT}")
  list(APPEND problems "exit status '${status}', expected ${EXPECT_EXIT}")
endif()
if(DEFINED STDOUT_MATCHES AND NOT out MATCHES "${STDOUT_MATCHES}")
  list(APPEND problems "stdout does not match '${STDOUT_MATCHES}'")
endif()
if(DEFINED STDERR_MATCHES AND NOT err MATCHES "${STDERR_MATCHES}")
  list(APPEND problems "stderr does not match '${STDERR_MATCHES}'")
endif()
if(STDERR_EMPTY AND NOT err STREQUAL "")
  list(APPEND problems "stderr is not empty")
endif()
if(problems)
  string(REPLACE ";" "\n  " problems "${problems}")
  message(FATAL_ERROR "gqmesh ${ARGS}:\n  ${problems}\n--- stdout ---\n${out}\n--- stderr ---\n${err}")
endif()
