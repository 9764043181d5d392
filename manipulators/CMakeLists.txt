# manipulators/: the exact model (Chain), DH-file parsing, the built-in catalogue.

# The GiNaC-free vocabulary that numeric/ may use too (kinds.hpp, numeric_chain.hpp).
add_library(singscope_vocabulary kinds.cpp)
add_library(singscope::vocabulary ALIAS singscope_vocabulary)
target_include_directories(singscope_vocabulary PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<INSTALL_INTERFACE:include/singscope>)
target_link_libraries(singscope_vocabulary PRIVATE singscope::warnings)

add_library(singscope_manipulators
  errors.cpp
  symbols.cpp
  chain.cpp
  to_numeric.cpp
)
add_library(singscope::manipulators ALIAS singscope_manipulators)
target_link_libraries(singscope_manipulators
  PUBLIC singscope::vocabulary PkgConfig::GINAC PkgConfig::CLN
  PRIVATE singscope::warnings yaml-cpp)
