# Tests of pipeline/: what one analysis assembles, over the catalogue, URDF arms and the
# singular-set pictures, against independent Jacobians and published verdicts.
singscope_add_test(genericity_catalogue SOURCES test_genericity_catalogue.cpp
                   LIBS singscope::pipeline singscope::manipulators)
singscope_add_test(urdf_kinematics SOURCES test_urdf_kinematics.cpp
                   LIBS singscope::pipeline singscope::manipulators singscope::numeric Eigen3::Eigen)
# Pictures of a non-square J's singular-set families: the pipeline against an independent DH
# Jacobian and the report's own texts read back, and `analyze -o` writing them beside the report.
# One CTest test per test case, so that each stays short under the sanitizers.
add_executable(test_family_pictures test_family_pictures.cpp)
target_link_libraries(test_family_pictures PRIVATE singscope::pipeline singscope::manipulators
  Eigen3::Eigen Boost::unit_test_framework singscope::warnings)
target_compile_definitions(test_family_pictures PRIVATE BOOST_TEST_DYN_LINK
  SINGSCOPE_SOURCE_DIR="${PROJECT_SOURCE_DIR}" SINGSCOPE_EXE="$<TARGET_FILE:singscope>")
target_include_directories(test_family_pictures PRIVATE ${PROJECT_SOURCE_DIR})
add_dependencies(test_family_pictures singscope)
foreach(case IN ITEMS the_rule_picks_the_iiwa_elbow_first_then_a_codimension_two_family
                      the_elbow_curve_is_singular_and_the_heat_map_is_the_oracles_sigma
                      markers_sit_at_the_witnesses_and_curves_where_the_drawn_equation_vanishes
                      metres_and_millimetres_give_the_same_pictures
                      a_five_joint_arm_gets_pictures_of_its_families
                      analyze_writes_the_family_pictures_beside_the_report)
  add_test(NAME family_pictures.${case} COMMAND test_family_pictures --run_test=${case})
endforeach()
# The factor pictures' slices: not singular everywhere, the drawn function crossing them.
singscope_add_test(factor_pictures SOURCES test_factor_pictures.cpp
                   LIBS singscope::pipeline singscope::manipulators)
target_include_directories(test_factor_pictures PRIVATE ${PROJECT_SOURCE_DIR})
