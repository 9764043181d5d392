# singscope_add_design_check(NAME <name> ROBOT <file|built-in name> [REQUIRE <requirement>...]
#                            [BASELINE <report.json>] [OPTIONS <singscope option>...]
#                            [TIMEOUT <seconds>] [WILL_FAIL])
#
# Adds the CTest test <name>, which runs
#   singscope check <ROBOT> --require <r1> --require <r2> ... [--baseline <BASELINE>] <OPTIONS...>
# and passes when every requirement holds (exit 0). With WILL_FAIL it passes only when a
# requirement does not hold (exit 1): a usage error (2), a limit (3) or a crash still fails it,
# so an expected failure cannot hide a broken test. Relative ROBOT and BASELINE paths are taken
# from the current source directory; a ROBOT that is no file there is passed on as a built-in
# name (`singscope list`). OPTIONS go to `singscope check` as they are, e.g. --no-numeric,
# --task position, --timeout 60. REQUIRE accepts generic, not-degenerate, agreement and
# generic-within-limits (docs/ci.md). The test gets the label `singscope`.
#
# The program run is, in this order: the SINGSCOPE_EXECUTABLE variable when set, the imported
# singscope::exe of find_package(singscope), or the in-tree `singscope` target.
#
# This file is also the test driver: ctest runs it with `cmake -P` (see the end of the file).

if(NOT CMAKE_SCRIPT_MODE_FILE)

set(_SINGSCOPE_DESIGN_CHECK_FILE ${CMAKE_CURRENT_LIST_FILE})

function(singscope_add_design_check)
  cmake_parse_arguments(PARSE_ARGV 0 SC "WILL_FAIL" "NAME;ROBOT;BASELINE;TIMEOUT" "REQUIRE;OPTIONS")
  if(SC_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "singscope_add_design_check: unknown arguments ${SC_UNPARSED_ARGUMENTS}")
  endif()
  if(NOT SC_NAME OR NOT SC_ROBOT)
    message(FATAL_ERROR "singscope_add_design_check needs NAME <name> and ROBOT <file>")
  endif()
  if(NOT SC_REQUIRE AND NOT SC_BASELINE)
    message(FATAL_ERROR "singscope_add_design_check(${SC_NAME}): give REQUIRE <requirement...>, BASELINE <file> or both")
  endif()

  if(DEFINED SINGSCOPE_EXECUTABLE AND SINGSCOPE_EXECUTABLE)
    set(exe ${SINGSCOPE_EXECUTABLE})
  elseif(TARGET singscope::exe)
    set(exe $<TARGET_FILE:singscope::exe>)
  elseif(TARGET singscope)
    set(exe $<TARGET_FILE:singscope>)
  else()
    message(FATAL_ERROR "singscope_add_design_check: no singscope program; call find_package(singscope) "
                        "or set SINGSCOPE_EXECUTABLE")
  endif()

  set(robot ${SC_ROBOT})
  if(NOT IS_ABSOLUTE "${robot}" AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${robot})
    set(robot ${CMAKE_CURRENT_SOURCE_DIR}/${robot})
  endif()
  set(args check ${robot})
  foreach(requirement IN LISTS SC_REQUIRE)
    list(APPEND args --require ${requirement})
  endforeach()
  if(SC_BASELINE)
    cmake_path(ABSOLUTE_PATH SC_BASELINE BASE_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR} OUTPUT_VARIABLE baseline)
    list(APPEND args --baseline ${baseline})
  endif()
  list(APPEND args ${SC_OPTIONS})

  if(SC_WILL_FAIL)
    set(expected 1)
  else()
    set(expected 0)
  endif()
  # The argument list crosses the command line of `cmake -P` as one -D value.
  string(REPLACE ";" "$<SEMICOLON>" args "${args}")
  add_test(NAME ${SC_NAME}
    COMMAND ${CMAKE_COMMAND} "-DSINGSCOPE_EXECUTABLE=${exe}" "-DSINGSCOPE_ARGS=${args}"
            -DSINGSCOPE_EXPECTED=${expected} -P ${_SINGSCOPE_DESIGN_CHECK_FILE})
  set_property(TEST ${SC_NAME} APPEND PROPERTY LABELS singscope)
  if(SC_TIMEOUT)
    set_property(TEST ${SC_NAME} PROPERTY TIMEOUT ${SC_TIMEOUT})
  endif()
endfunction()

else()

# Driver: runs `singscope <SINGSCOPE_ARGS>` (its output goes to the test log) and compares the
# exit code with SINGSCOPE_EXPECTED (0: requirements hold, 1: a requirement fails).
set(_singscope_meaning_0 "every requirement holds")
set(_singscope_meaning_1 "a requirement does not hold")
set(_singscope_meaning_2 "usage error or invalid input")
set(_singscope_meaning_3 "a resource limit was reached")
string(REPLACE ";" " " _singscope_command "${SINGSCOPE_EXECUTABLE};${SINGSCOPE_ARGS}")
message("${_singscope_command}")
execute_process(COMMAND ${SINGSCOPE_EXECUTABLE} ${SINGSCOPE_ARGS} RESULT_VARIABLE _singscope_rc)
if(NOT _singscope_rc STREQUAL SINGSCOPE_EXPECTED)
  set(_singscope_got "${_singscope_rc}")
  if(DEFINED _singscope_meaning_${_singscope_rc})
    string(APPEND _singscope_got " (${_singscope_meaning_${_singscope_rc}})")
  endif()
  message(FATAL_ERROR "singscope check exited with ${_singscope_got}; expected ${SINGSCOPE_EXPECTED} "
                      "(${_singscope_meaning_${SINGSCOPE_EXPECTED}})")
endif()
message("singscope check exited with ${_singscope_rc} as expected (${_singscope_meaning_${_singscope_rc}})")

endif()
