# python/: the Python module `singscope` (pybind11) over the libraries. Built when Python 3's
# development files and pybind11 are found (Debian: python3-dev, pybind11-dev); otherwise the
# configuration says why and goes on without it. The stage libraries are static, so the top-level
# CMakeLists builds them position-independent when SINGSCOPE_PYTHON is on.
if(SINGSCOPE_SANITIZE)
  message(STATUS "singscope Python module: not built with SINGSCOPE_SANITIZE (the interpreter does not load the sanitizer runtime)")
  return()
endif()
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  # Debian's interpreter, the one python3-numpy and python3-pytest install for.
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module QUIET)
find_package(pybind11 CONFIG QUIET)
if(NOT Python3_Development.Module_FOUND OR NOT pybind11_FOUND)
  message(STATUS "singscope Python module: not built (needs python3-dev and pybind11-dev; scripts/setup-debian.sh installs them)")
  return()
endif()

pybind11_add_module(singscope_python MODULE
  singscope_module.cpp
  ${PROJECT_SOURCE_DIR}/cli/robot_input.cpp
  ${PROJECT_SOURCE_DIR}/cli/parallel_input.cpp)
set_target_properties(singscope_python PROPERTIES OUTPUT_NAME singscope
                      LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python)
target_include_directories(singscope_python PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(singscope_python PRIVATE SINGSCOPE_VERSION="${PROJECT_VERSION}")
target_link_libraries(singscope_python PRIVATE singscope::pipeline singscope::numeric singscope::manipulators
  CLI11::CLI11 nlohmann_json::nlohmann_json)
set(SINGSCOPE_PYTHON_MODULE_DIR ${PROJECT_BINARY_DIR}/python PARENT_SCOPE)
set(SINGSCOPE_PYTHON_EXECUTABLE ${Python3_EXECUTABLE} PARENT_SCOPE)

# Where `cmake --install` puts it: the interpreter's site directory under the install prefix that
# the interpreter reads (Debian: lib/python3/dist-packages for /usr, lib/python3.X/dist-packages
# for /usr/local; a virtual environment's site-packages), else <prefix>/lib/python3/dist-packages.
execute_process(
  COMMAND ${Python3_EXECUTABLE} -c
    "import site, sys, os\nprefix = os.path.abspath(sys.argv[1])\nfor d in site.getsitepackages([prefix]):\n    if d in sys.path and d.startswith(prefix + os.sep):\n        print(os.path.relpath(d, prefix)); break\nelse:\n    print('lib/python3/dist-packages')"
    ${CMAKE_INSTALL_PREFIX}
  OUTPUT_VARIABLE singscope_python_site OUTPUT_STRIP_TRAILING_WHITESPACE)
set(SINGSCOPE_PYTHON_INSTALL_DIR ${singscope_python_site} CACHE STRING
    "Where cmake --install puts the Python module (relative to the prefix)")
install(TARGETS singscope_python LIBRARY DESTINATION ${SINGSCOPE_PYTHON_INSTALL_DIR} COMPONENT python)
message(STATUS "singscope Python module: built for ${Python3_EXECUTABLE}, installed into <prefix>/${SINGSCOPE_PYTHON_INSTALL_DIR}")
set(SINGSCOPE_PYTHON_INSTALL_DIR ${SINGSCOPE_PYTHON_INSTALL_DIR} PARENT_SCOPE)
