# Warnings for the project's own targets (not for third-party headers, included as SYSTEM).
add_library(singscope_warnings INTERFACE)
target_compile_options(singscope_warnings INTERFACE
  $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor
                                 -Wold-style-cast -Wcast-align -Woverloaded-virtual -Wimplicit-fallthrough>)
add_library(singscope::warnings ALIAS singscope_warnings)
include(SingscopeSanitizers)
