# Tests of the singscope executable (CONTRACT 1-3): the test program runs the built binary.
singscope_add_test(cli SOURCES test_cli.cpp LIBS singscope::manipulators)
target_compile_definitions(test_cli PRIVATE SINGSCOPE_EXE="$<TARGET_FILE:singscope>")
add_dependencies(test_cli singscope)
