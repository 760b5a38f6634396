# hexref's Python module (spec/library.md): built when pybind11 is found (Debian pybind11-dev), against the system
# Python (/usr/bin/python3: numpy and meshio come from Debian). The package lands in <build>/python/hexref.
if(NOT DEFINED PYTHON_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(PYTHON_EXECUTABLE /usr/bin/python3)
endif()
find_package(pybind11 CONFIG QUIET)
if(NOT pybind11_FOUND)
  message(STATUS "hexref: pybind11 not found (apt-get install pybind11-dev): the Python module is not built")
  return()
endif()
set(HEXREF_PYTHON_DIR ${CMAKE_BINARY_DIR}/python PARENT_SCOPE)
pybind11_add_module(hexref_python module.cpp)
set_target_properties(hexref_python PROPERTIES OUTPUT_NAME _hexref LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python/hexref)
target_link_libraries(hexref_python PRIVATE hexref_shared)
add_custom_command(TARGET hexref_python POST_BUILD
                   COMMAND ${CMAKE_COMMAND} -E copy_if_different ${CMAKE_CURRENT_SOURCE_DIR}/hexref/__init__.py
                           ${CMAKE_BINARY_DIR}/python/hexref/__init__.py)
