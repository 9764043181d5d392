# The Python module's pytest suite (python/), against the singscope program. Without the module
# (no Python development files or pybind11) there is no test; without pytest or NumPy the test
# reports itself skipped.
if(TARGET singscope_python)
  execute_process(COMMAND ${SINGSCOPE_PYTHON_EXECUTABLE} -c "import pytest, numpy"
                  RESULT_VARIABLE singscope_pytest_missing OUTPUT_QUIET ERROR_QUIET)
  if(singscope_pytest_missing)
    add_test(NAME python_module COMMAND ${CMAKE_COMMAND} -E echo
             "skipped: python3-pytest and python3-numpy are needed (scripts/setup-debian.sh installs them)")
    set_tests_properties(python_module PROPERTIES SKIP_REGULAR_EXPRESSION "skipped:")
  else()
    add_test(NAME python_module
             COMMAND ${SINGSCOPE_PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR})
    set_tests_properties(python_module PROPERTIES ENVIRONMENT
      "PYTHONPATH=${SINGSCOPE_PYTHON_MODULE_DIR};SINGSCOPE_EXE=$<TARGET_FILE:singscope>;SINGSCOPE_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
  endif()
  # `cmake --install --component python` into a scratch prefix puts a module that imports from there.
  add_test(NAME python_module_install
           COMMAND bash -euc [=[
             prefix=$(mktemp -d); trap 'rm -rf "$prefix"' EXIT
             "$1" --install "$2" --prefix "$prefix" --component python >/dev/null
             PYTHONPATH="$prefix/$3" "$4" -c "import singscope, sys; p = singscope.__file__; print(p); sys.exit(not p.startswith(sys.argv[1]))" "$prefix"
           ]=] install ${CMAKE_COMMAND} ${PROJECT_BINARY_DIR} ${SINGSCOPE_PYTHON_INSTALL_DIR} ${SINGSCOPE_PYTHON_EXECUTABLE})
endif()
