# Tests of the singscope executable (CONTRACT 1-3): the test program runs the built binary.
singscope_add_test(cli SOURCES test_cli.cpp LIBS singscope::manipulators)
target_compile_definitions(test_cli PRIVATE SINGSCOPE_EXE="$<TARGET_FILE:singscope>")
add_dependencies(test_cli singscope)

singscope_add_test(end_to_end SOURCES test_end_to_end.cpp LIBS singscope::manipulators nlohmann_json::nlohmann_json)
target_compile_definitions(test_end_to_end PRIVATE SINGSCOPE_EXE="$<TARGET_FILE:singscope>")
add_dependencies(test_end_to_end singscope)
set_tests_properties(end_to_end PROPERTIES TIMEOUT 900)

singscope_add_test(robustness SOURCES test_robustness.cpp LIBS singscope::manipulators nlohmann_json::nlohmann_json)
target_compile_definitions(test_robustness PRIVATE SINGSCOPE_EXE="$<TARGET_FILE:singscope>")
add_dependencies(test_robustness singscope)
set_tests_properties(robustness PROPERTIES TIMEOUT 900)

singscope_add_test(urdf_cli SOURCES test_urdf_cli.cpp LIBS singscope::reports nlohmann_json::nlohmann_json)
target_compile_definitions(test_urdf_cli PRIVATE SINGSCOPE_EXE="$<TARGET_FILE:singscope>")
add_dependencies(test_urdf_cli singscope)

# Design sweeps: the plan, the merge and the summary, without the program.
singscope_add_test(sweep_plan SOURCES test_sweep_plan.cpp LIBS singscope_sweep)
# ... and the program: shards (under GNU parallel when installed) against one process, each point
# against `analyze`, bad input.
singscope_add_test(sweep_cli SOURCES test_sweep_cli.cpp LIBS singscope::manipulators nlohmann_json::nlohmann_json)
target_compile_definitions(test_sweep_cli PRIVATE SINGSCOPE_EXE="$<TARGET_FILE:singscope>")
add_dependencies(test_sweep_cli singscope)
# The GNU parallel and Slurm command lines of docs/sweeps.md, run locally.
add_test(NAME sweep_docs
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sweep_docs_commands.sh $<TARGET_FILE:singscope> ${PROJECT_SOURCE_DIR})
