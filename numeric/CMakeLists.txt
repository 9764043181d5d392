# numeric/: compiled J(q), SVD sampling, agreement checks. Never depends on GiNaC.
add_library(singscope_numeric
)
add_library(singscope::numeric ALIAS singscope_numeric)
target_link_libraries(singscope_numeric
  PUBLIC singscope::vocabulary Eigen3::Eigen
  PRIVATE singscope::warnings)
