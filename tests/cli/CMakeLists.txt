# Tests of the singscope executable (docs/command-line.md): the test program runs the built binary.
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

singscope_add_test(path_cli SOURCES test_path_cli.cpp LIBS nlohmann_json::nlohmann_json)
target_compile_definitions(test_path_cli PRIVATE SINGSCOPE_EXE="$<TARGET_FILE:singscope>"
                           SINGSCOPE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(test_path_cli singscope)
singscope_add_test(path_non_square SOURCES test_path_nonsquare.cpp LIBS nlohmann_json::nlohmann_json)
target_compile_definitions(test_path_non_square PRIVATE SINGSCOPE_EXE="$<TARGET_FILE:singscope>")
target_include_directories(test_path_non_square PRIVATE ${PROJECT_SOURCE_DIR})
add_dependencies(test_path_non_square singscope)

# Compiles the generated headers with the project's own compilers.
enable_language(C)
singscope_add_test(codegen SOURCES test_codegen.cpp
                   LIBS singscope::symbolic singscope::numeric singscope::manipulators Eigen3::Eigen)
target_compile_definitions(test_codegen PRIVATE SINGSCOPE_EXE="$<TARGET_FILE:singscope>"
                           SINGSCOPE_CXX="${CMAKE_CXX_COMPILER}" SINGSCOPE_CC="${CMAKE_C_COMPILER}"
                           SINGSCOPE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(test_codegen singscope)
set_source_files_properties(test_codegen.cpp PROPERTIES COMPILE_OPTIONS
  "$<$<AND:$<CXX_COMPILER_ID:GNU>,$<VERSION_LESS:$<CXX_COMPILER_VERSION>,13>>:-Wno-restrict>")

# Design sweeps: the plan, the merge and the summary, without the program.
singscope_add_test(sweep_plan SOURCES test_sweep_plan.cpp LIBS singscope_sweep)
# ... and the program: shards (under GNU parallel when installed) against one process, each point
# against `analyze`, bad input.
# One CTest test per test case, so that each stays short.
add_executable(test_sweep_cli test_sweep_cli.cpp)
target_link_libraries(test_sweep_cli PRIVATE singscope::manipulators nlohmann_json::nlohmann_json
  Boost::unit_test_framework singscope::warnings)
target_compile_definitions(test_sweep_cli PRIVATE BOOST_TEST_DYN_LINK SINGSCOPE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  SINGSCOPE_EXE="$<TARGET_FILE:singscope>")
add_dependencies(test_sweep_cli singscope)
foreach(case IN ITEMS shards_merged_equal_the_single_process_byte_for_byte
                      every_points_report_is_that_of_analyze_on_its_design
                      map_draws_the_family_conditions_between_cells_of_different_verdicts
                      random_points_with_numeric_checks_match_analyze_with_the_same_options
                      bad_input_is_located_and_exits_2
                      a_point_past_its_time_limit_is_undecided_as_with_analyze)
  add_test(NAME sweep_cli.${case} COMMAND test_sweep_cli --run_test=${case})
endforeach()
# The GNU parallel and Slurm command lines of docs/sweeps.md, run locally.
add_test(NAME sweep_docs
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sweep_docs_commands.sh $<TARGET_FILE:singscope> ${PROJECT_SOURCE_DIR})

# The same report alone and with the CPU saturated (deterministic work budgets).
singscope_add_test(under_load SOURCES test_under_load.cpp LIBS singscope::manipulators nlohmann_json::nlohmann_json)
target_compile_definitions(test_under_load PRIVATE SINGSCOPE_EXE="$<TARGET_FILE:singscope>")
add_dependencies(test_under_load singscope)
# analyze --thresholds against an independent DH Jacobian and Eigen's SVD.
singscope_add_test(thresholds_cli SOURCES test_thresholds_cli.cpp LIBS nlohmann_json::nlohmann_json Eigen3::Eigen)
target_compile_definitions(test_thresholds_cli PRIVATE SINGSCOPE_EXE="$<TARGET_FILE:singscope>")
target_include_directories(test_thresholds_cli PRIVATE ${PROJECT_SOURCE_DIR})
add_dependencies(test_thresholds_cli singscope)

singscope_add_test(report_wording SOURCES test_report_wording.cpp LIBS nlohmann_json::nlohmann_json)
target_compile_definitions(test_report_wording PRIVATE SINGSCOPE_EXE="$<TARGET_FILE:singscope>")
target_include_directories(test_report_wording PRIVATE ${PROJECT_SOURCE_DIR})
add_dependencies(test_report_wording singscope)
