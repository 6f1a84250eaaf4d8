# The Python module: package ogsgg (ogsgg/__init__.py) around the native ogsgg._core (pybind11, numpy
# arrays in and out). In the build tree it is assembled in <build>/python (PYTHONPATH=<build>/python);
# installed in <prefix>/lib/python3/dist-packages (Debian's place for packaged modules).
# Debian's interpreter (the one python3-numpy, python3-pytest and the package serve), not one earlier on PATH
# such as pyenv's; -DPython3_EXECUTABLE=... chooses another.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 3.9 COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.6 CONFIG QUIET)
if(NOT Python3_FOUND OR NOT pybind11_FOUND)
  message(STATUS "Python module skipped: needs python3-dev and pybind11-dev (found Python3: ${Python3_FOUND}, pybind11: ${pybind11_FOUND})")
  return()
endif()
set(OGSGG_PYTHON_VERSION "${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}" PARENT_SCOPE)  # for the package's dependency
message(STATUS "Python module: ogsgg for Python ${Python3_VERSION} (pybind11 ${pybind11_VERSION})")

set(OGSGG_PYTHON_DIR "${CMAKE_BINARY_DIR}/python")
set(OGSGG_PYTHON_INSTALL_DIR "lib/python3/dist-packages" CACHE STRING "Where the ogsgg package is installed, relative to the prefix")
# NO_EXTRAS: no link-time optimisation (minutes on two cores) and no stripping (the debug info stays usable).
pybind11_add_module(ogsgg_python MODULE NO_EXTRAS src/module.cpp src/py_common.cpp src/py_curate.cpp src/py_dataset.cpp src/py_eval.cpp src/py_ontology.cpp)
target_link_libraries(ogsgg_python PRIVATE ogsgg_defaults ogsgg_curate ogsgg_eval ogsgg_ontology ogsgg_scene ogsgg_scores ogsgg_util)
target_compile_definitions(ogsgg_python PRIVATE OGSGG_VERSION="${PROJECT_VERSION}")
set_target_properties(ogsgg_python PROPERTIES OUTPUT_NAME _core LIBRARY_OUTPUT_DIRECTORY "${OGSGG_PYTHON_DIR}/ogsgg"
                                              CXX_VISIBILITY_PRESET hidden)
target_link_options(ogsgg_python PRIVATE LINKER:--exclude-libs,ALL)
# pybind11's headers trip the project's stricter warnings.
target_compile_options(ogsgg_python PRIVATE -Wno-old-style-cast -Wno-shadow)
# Copied at configure time, and again whenever it changes (configure_file makes the build re-run CMake then).
configure_file(ogsgg/__init__.py ${OGSGG_PYTHON_DIR}/ogsgg/__init__.py COPYONLY)

install(TARGETS ogsgg_python LIBRARY DESTINATION ${OGSGG_PYTHON_INSTALL_DIR}/ogsgg COMPONENT python)
install(FILES ogsgg/__init__.py DESTINATION ${OGSGG_PYTHON_INSTALL_DIR}/ogsgg COMPONENT python)

if(OGSGG_BUILD_TESTS)
  execute_process(COMMAND ${Python3_EXECUTABLE} -c "import pytest, numpy" RESULT_VARIABLE _ogsgg_pytest OUTPUT_QUIET ERROR_QUIET)
  if(_ogsgg_pytest EQUAL 0)
    add_test(NAME python/pytest
             COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests
             WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    set_tests_properties(python/pytest PROPERTIES ENVIRONMENT "PYTHONPATH=${OGSGG_PYTHON_DIR};OGSGG_CLI=$<TARGET_FILE:ogsgg>")
  else()
    message(STATUS "python/pytest not registered: needs python3-pytest and python3-numpy")
  endif()
endif()
