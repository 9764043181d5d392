# symbolic/: trig polynomial ring, kinematics and Jacobian, determinant, singularity functions,
# classification, genericity (DESIGN.md items 1-7).
add_library(singscope_symbolic
)
add_library(singscope::symbolic ALIAS singscope_symbolic)
target_link_libraries(singscope_symbolic
  PUBLIC singscope::manipulators
  PRIVATE singscope::warnings singscope::flint)
