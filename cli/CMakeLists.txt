# cli/: the singscope program (CONTRACT 1-3). The only place besides manipulators/ that does I/O.
# Each verb is one file <verb>_verb.cpp, declared in verbs.hpp and registered in main.cpp.
add_executable(singscope
  main.cpp
  robot_input.cpp
  list_verb.cpp
)
set_target_properties(singscope PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_include_directories(singscope PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(singscope PRIVATE SINGSCOPE_VERSION="${PROJECT_VERSION}")
target_link_libraries(singscope PRIVATE singscope::manipulators CLI11::CLI11 fmt::fmt singscope::warnings)
