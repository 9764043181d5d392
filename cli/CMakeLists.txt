# cli/: the singscope program (docs/command-line.md). The only place besides manipulators/ that does I/O.
# Each verb is one file <verb>_verb.cpp, declared in verbs.hpp and registered in main.cpp.

# Design sweeps' plan, output lines, merge and summary (no analysis), testable without the program.
add_library(singscope_sweep STATIC sweep_plan.cpp sweep_merge.cpp sweep_curves.cpp)
target_include_directories(singscope_sweep PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(singscope_sweep
  PUBLIC singscope::manipulators singscope::reports nlohmann_json::nlohmann_json
  PRIVATE yaml-cpp fmt::fmt singscope::warnings)

add_executable(singscope
  main.cpp
  usage_errors.cpp
  robot_input.cpp
  analysis_options.cpp
  analyze_verb.cpp
  check_verb.cpp
  requirements.cpp
  parallel_input.cpp
  jacobian_verb.cpp
  list_verb.cpp
  sample_verb.cpp
  path_verb.cpp
  codegen_verb.cpp
  sweep_verb.cpp
  watchdog.cpp
)
set_target_properties(singscope PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
# GiNaC and CLN linked statically into the program alone when SINGSCOPE_STATIC_GINAC is on
# (cmake/SingscopeDependencies.cmake).
set_target_properties(singscope PROPERTIES SINGSCOPE_STATIC_GINAC ${SINGSCOPE_STATIC_GINAC})
target_include_directories(singscope PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(singscope PRIVATE SINGSCOPE_VERSION="${PROJECT_VERSION}")
target_link_libraries(singscope PRIVATE singscope_sweep singscope::pipeline singscope::numeric singscope::reports singscope::manipulators
  CLI11::CLI11 nlohmann_json::nlohmann_json fmt::fmt singscope::warnings)
