# cmake -DCARTPOLE=<binary> -DARGS="<arguments, space-separated>" -DMESSAGE=<text> -P expect_refusal.cmake
# A command that this build cannot do (a module left out) must exit 1 with "error: " and MESSAGE.
separate_arguments(arguments UNIX_COMMAND "${ARGS}")
execute_process(COMMAND ${CARTPOLE} ${arguments} RESULT_VARIABLE exit_code OUTPUT_VARIABLE output ERROR_VARIABLE errors)
message(STATUS "cartpole ${ARGS}:\n${output}${errors}")
if(NOT exit_code EQUAL 1)
  message(FATAL_ERROR "expected exit code 1 from cartpole ${ARGS}, got '${exit_code}'")
endif()
string(FIND "${errors}" "error: " at_error)
string(FIND "${errors}" "${MESSAGE}" at_message)
if(NOT at_error EQUAL 0 OR at_message EQUAL -1)
  message(FATAL_ERROR "expected stderr 'error: ...${MESSAGE}', got '${errors}'")
endif()
