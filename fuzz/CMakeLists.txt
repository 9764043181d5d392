# libFuzzer targets for the parsers that read user text: DH files, expressions, URDF and parallel
# mechanism files. Configured only with
# -DSINGSCOPE_FUZZ=ON and clang (scripts/fuzz.sh: build-fuzz with clang++-14); the parsing library
# is instrumented for coverage here, and everything runs under ASan + UBSan.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "SINGSCOPE_FUZZ=ON needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++-14")
endif()

set(singscope_fuzz_flags -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
                         -fno-omit-frame-pointer)
foreach(lib singscope_manipulators singscope_vocabulary)
  target_compile_options(${lib} PRIVATE ${singscope_fuzz_flags})
endforeach()

foreach(target fuzz_dh_file fuzz_expression fuzz_urdf fuzz_parallel)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE singscope::manipulators singscope::warnings)
  target_compile_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined
                                           -fno-omit-frame-pointer)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined)
endforeach()
