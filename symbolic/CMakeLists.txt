# symbolic/: trig polynomial ring, kinematics and Jacobian, determinant, singularity functions,
# classification, genericity (DESIGN.md items 1-7).
add_library(singscope_symbolic
  trig_ring.cpp
  kinematics.cpp
  jacobian.cpp
  determinant.cpp
  trig_factorization.cpp
  compound_angles.cpp
  singularity_functions.cpp
)
add_library(singscope::symbolic ALIAS singscope_symbolic)
target_link_libraries(singscope_symbolic
  PUBLIC singscope::manipulators
  PRIVATE singscope::warnings singscope::flint)
