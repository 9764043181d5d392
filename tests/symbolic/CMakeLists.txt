# Tests of symbolic/ (one file per algorithm).
if(TARGET singscope::symbolic)
  singscope_add_test(ideal SOURCES test_ideal.cpp LIBS singscope::symbolic)
  singscope_add_test(real_roots SOURCES test_real_roots.cpp LIBS singscope::symbolic)
  singscope_add_test(genericity SOURCES test_genericity.cpp LIBS singscope::symbolic)
endif()
