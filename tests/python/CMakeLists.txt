# The Python module's tests (label python), run by Debian's pytest against the module in
# the build tree; each file is one ctest test so that ctest -j runs them side by side.
file(GLOB AUVPLAN_PYTHON_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.py)
foreach(f IN LISTS AUVPLAN_PYTHON_TESTS)
  get_filename_component(_name ${f} NAME_WE)
  string(REGEX REPLACE "^test_" "" _name ${_name})
  add_test(NAME python.${_name}
    COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${f}
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set(_env
    PYTHONPATH=${PROJECT_BINARY_DIR}/python
    AUVPLAN_SOURCE_DIR=${PROJECT_SOURCE_DIR}
    AUVPLAN_TEST_TMP=${CMAKE_CURRENT_BINARY_DIR}/tmp
    AUVPLAN_BUILD_DIR=${PROJECT_BINARY_DIR}
    AUVPLAN_PYTHON_INSTALL_DIR=${AUVPLAN_PYTHON_INSTALL_DIR}
    CMAKE_COMMAND=${CMAKE_COMMAND}
    PYTHONDONTWRITEBYTECODE=1)
  if(TARGET auvplan_cli)
    list(APPEND _env AUVPLAN_CLI=$<TARGET_FILE:auvplan_cli>)
  endif()
  set_tests_properties(python.${_name} PROPERTIES LABELS python TIMEOUT 900 ENVIRONMENT "${_env}")
endforeach()
