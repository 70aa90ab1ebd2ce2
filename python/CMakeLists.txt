# The Python module `auvplan` (README, "From Python"): a pybind11 extension auvplan._core
# over the library, and the pure-Python package around it (the Gymnasium-style AuvEnv,
# VecAuvEnv, load_policy, evaluate, simulate). Built against Debian's python3, because the
# numpy, pytest and torch it is used with are Debian's packages in /usr/lib/python3.
set(AUVPLAN_PYTHON "AUTO" CACHE STRING
  "Build the Python module: ON, OFF, or AUTO (when pybind11 and python3 are found)")
set_property(CACHE AUVPLAN_PYTHON PROPERTY STRINGS AUTO ON OFF)
if(AUVPLAN_PYTHON STREQUAL "OFF")
  return()
endif()
# An extension module under a sanitizer needs the runtime preloaded into python3; the
# sanitizer and fuzz builds cover the library through its C++ tests instead.
if(AUVPLAN_PYTHON STREQUAL "AUTO" AND (AUVPLAN_SANITIZE OR AUVPLAN_FUZZ))
  return()
endif()
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
if(AUVPLAN_PYTHON STREQUAL "ON")
  find_package(Python3 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
  find_package(pybind11 2.6 CONFIG REQUIRED)
else()
  find_package(Python3 3.9 QUIET COMPONENTS Interpreter Development.Module)
  find_package(pybind11 2.6 CONFIG QUIET)
  if(NOT Python3_FOUND OR NOT pybind11_FOUND)
    message(STATUS "auvplan: no Python module (python3-dev and pybind11-dev not both found)")
    return()
  endif()
endif()
message(STATUS "auvplan: Python module for ${Python3_EXECUTABLE} (${Python3_VERSION})")

set(AUVPLAN_PYTHON_PACKAGE_DIR ${PROJECT_BINARY_DIR}/python/auvplan)
pybind11_add_module(auvplan_python MODULE NO_EXTRAS
  module.cpp env_bindings.cpp policy_bindings.cpp)
set_target_properties(auvplan_python PROPERTIES
  OUTPUT_NAME _core
  LIBRARY_OUTPUT_DIRECTORY ${AUVPLAN_PYTHON_PACKAGE_DIR})
target_link_libraries(auvplan_python PRIVATE auvplan)
target_include_directories(auvplan_python PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
auvplan_set_warnings(auvplan_python)
auvplan_set_optimisation(auvplan_python)

# The package's Python files beside the extension, so that PYTHONPATH=build/python works.
file(GLOB AUVPLAN_PYTHON_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/auvplan/*.py)
set(_copied)
foreach(f IN LISTS AUVPLAN_PYTHON_FILES)
  get_filename_component(_name ${f} NAME)
  add_custom_command(OUTPUT ${AUVPLAN_PYTHON_PACKAGE_DIR}/${_name}
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${f} ${AUVPLAN_PYTHON_PACKAGE_DIR}/${_name}
    DEPENDS ${f})
  list(APPEND _copied ${AUVPLAN_PYTHON_PACKAGE_DIR}/${_name})
endforeach()
add_custom_target(auvplan_python_files ALL DEPENDS ${_copied})
add_dependencies(auvplan_python auvplan_python_files)

# Debian's python3 looks in /usr/local/lib/python3.X/dist-packages for what is installed
# under the default prefix /usr/local.
set(AUVPLAN_PYTHON_INSTALL_DIR
  "lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages"
  CACHE STRING "Where `cmake --install` puts the auvplan Python package, under the prefix")
install(TARGETS auvplan_python LIBRARY DESTINATION ${AUVPLAN_PYTHON_INSTALL_DIR}/auvplan)
install(FILES ${AUVPLAN_PYTHON_FILES} DESTINATION ${AUVPLAN_PYTHON_INSTALL_DIR}/auvplan)

if(AUVPLAN_BUILD_TESTS)
  add_subdirectory(${PROJECT_SOURCE_DIR}/tests/python ${PROJECT_BINARY_DIR}/tests/python)
endif()
