# A project that uses an installed singscope: its arm designs are checked by ctest, and a small
# program links the analysis library. Configure it against an install prefix:
#   cmake --install <singscope-build> --prefix /opt/singscope
#   cmake -S examples/consumer -B build-consumer -DCMAKE_PREFIX_PATH=/opt/singscope
#   cmake --build build-consumer && ctest --test-dir build-consumer --output-on-failure
cmake_minimum_required(VERSION 3.25)
project(singscope_consumer LANGUAGES CXX)

find_package(singscope 0.1 REQUIRED)
message(STATUS "singscope ${singscope_VERSION}: ${SINGSCOPE_EXECUTABLE}")
enable_testing()

# The planar 2R can reach every point of its annulus: its det J = a1 a2 sin(q2) is not
# identically zero, and its singularity structure equals the stored report.
singscope_add_design_check(NAME planar2r_not_degenerate
  ROBOT designs/planar2r.yaml REQUIRE not-degenerate OPTIONS --no-numeric)
singscope_add_design_check(NAME planar2r_baseline
  ROBOT designs/planar2r.yaml BASELINE designs/planar2r.baseline.json OPTIONS --no-numeric)
# The elbow arm is not generic (Pai & Leu): its shoulder singularity meets the elbow one where
# the gradient of det J vanishes. The check must report that failure (exit 1).
singscope_add_design_check(NAME elbow_is_not_generic
  ROBOT designs/elbow.yaml REQUIRE generic OPTIONS --no-numeric WILL_FAIL)

# The library: count the singularity functions of a DH file.
add_executable(count_singularities count_singularities.cpp)
target_link_libraries(count_singularities PRIVATE singscope::singscope)
add_test(NAME count_singularities_planar2r
  COMMAND count_singularities ${CMAKE_CURRENT_SOURCE_DIR}/designs/planar2r.yaml)
set_tests_properties(count_singularities_planar2r PROPERTIES
  PASS_REGULAR_EXPRESSION "planar 2R \\(workcell\\): 1 singularity function")
