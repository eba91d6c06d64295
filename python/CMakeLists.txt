# The Python module: glint/ (the package) with _glint, its native part, built into
# BUILD/python/glint so that PYTHONPATH=BUILD/python imports it, and installed with glint.
# Debian's interpreter, whose NumPy and pytest the set-up installs, before any other on PATH.
set(Python3_FIND_UNVERSIONED_NAMES FIRST)
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module REQUIRED)
find_package(pybind11 CONFIG REQUIRED)

pybind11_add_module(glint_python module.cpp)
set_target_properties(glint_python PROPERTIES OUTPUT_NAME _glint
                      LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/python/glint")
target_link_libraries(glint_python PRIVATE glint_api)
configure_file(glint/__init__.py "${CMAKE_BINARY_DIR}/python/glint/__init__.py" COPYONLY)

set(GLINT_PYTHON_INSTALL_DIR
    "${CMAKE_INSTALL_LIBDIR}/python3.${Python3_VERSION_MINOR}/dist-packages/glint"
    CACHE STRING "Where the glint Python package is installed, under the prefix")
install(TARGETS glint_python LIBRARY DESTINATION "${GLINT_PYTHON_INSTALL_DIR}")
install(FILES glint/__init__.py DESTINATION "${GLINT_PYTHON_INSTALL_DIR}")

if(GLINT_BUILD_TESTS)
    add_test(NAME Python.pytest
             COMMAND Python3::Interpreter -m pytest -q -p no:cacheprovider
                     "${CMAKE_CURRENT_SOURCE_DIR}/tests")
    set_tests_properties(Python.pytest PROPERTIES
        ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;GLINT_SOURCE_DIR=${PROJECT_SOURCE_DIR};GLINT_EXECUTABLE=$<TARGET_FILE:glint>")
endif()
