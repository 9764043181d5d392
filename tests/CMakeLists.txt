# Boost.Test suites mirroring the source folders; `ctest` runs them all.
# singscope_add_test(<name> SOURCES <files...> LIBS <targets...>) adds executable test_<name>.
function(singscope_add_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(test_${name} ${T_SOURCES})
  target_link_libraries(test_${name} PRIVATE ${T_LIBS} Boost::unit_test_framework singscope::warnings)
  target_compile_definitions(test_${name} PRIVATE BOOST_TEST_DYN_LINK
    SINGSCOPE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_test(NAME ${name} COMMAND test_${name})
endfunction()

# Tests of the singscope executable: run by the test programs through this path.
set(SINGSCOPE_EXE $<TARGET_FILE:singscope>)

file(GLOB test_dirs LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} *)
foreach(dir IN LISTS test_dirs)
  if(IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/${dir} AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
