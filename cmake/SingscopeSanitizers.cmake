# SINGSCOPE_SANITIZE=ON: every target of the project built and linked with AddressSanitizer and
# UndefinedBehaviorSanitizer (scripts/sanitize.sh: build-asan). Undefined behaviour is fatal
# (-fno-sanitize-recover) so that ctest fails on the first report.
option(SINGSCOPE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(SINGSCOPE_SANITIZE)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    message(FATAL_ERROR "SINGSCOPE_SANITIZE=ON needs GCC or Clang")
  endif()
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
