# A damped-least-squares servo loop on a header from `singscope codegen` (built and run by ctest).
set(servo_header ${CMAKE_CURRENT_BINARY_DIR}/generated/puma560_generated.hpp)
add_custom_command(OUTPUT ${servo_header}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_CURRENT_BINARY_DIR}/generated
  # Under the sanitizer build, the leak checker would fail on GiNaC's and CLN's static caches
  # (scripts/sanitize.sh switches it off for the same reason).
  COMMAND ${CMAKE_COMMAND} -E env ASAN_OPTIONS=detect_leaks=0
          $<TARGET_FILE:singscope> codegen puma560 --lang cpp --namespace puma560_generated -o ${servo_header}
  DEPENDS singscope
  COMMENT "Generating the PUMA 560 header for the servo example (singscope codegen)"
  VERBATIM)
add_executable(servo_example servo_loop.cpp ${servo_header})
target_include_directories(servo_example PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_compile_options(servo_example PRIVATE -Wall -Wextra -Werror)
if(SINGSCOPE_BUILD_TESTS)
  add_test(NAME servo_example COMMAND servo_example)
endif()
