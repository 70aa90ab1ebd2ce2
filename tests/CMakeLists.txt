find_package(GTest REQUIRED)
include(GoogleTest)

# One test executable per module and kind: tests/<m>/*_test.cpp are quick (label
# unit); *_slow_test.cpp are long-running (label slow); *_learning_test.cpp train a
# policy to a stated return (label learning). Only `unit` is the quick suite.
# support/*.cpp go into every executable; alloc_counter.cpp among them replaces the
# allocation functions, so each program has exactly one copy of the replacements.
file(GLOB AUVPLAN_TEST_SUPPORT CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/support/*.cpp)
# The allocation replacements stay a translation unit of their own, out of the unity batches.
set_source_files_properties(${AUVPLAN_TEST_SUPPORT} PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
foreach(m IN LISTS AUVPLAN_MODULES)
  file(GLOB _all CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${m}/*_test.cpp)
  file(GLOB _slow CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${m}/*_slow_test.cpp)
  file(GLOB _learning CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${m}/*_learning_test.cpp)
  set(_quick ${_all})
  foreach(_f IN LISTS _slow _learning)
    list(REMOVE_ITEM _quick ${_f})
  endforeach()
  foreach(kind quick slow learning)
    if(kind STREQUAL "quick")
      set(_files ${_quick})
      set(_label unit)
      set(_timeout 600)
      set(_cost 1)
      set(_exe auvplan_${m}_tests)
    elseif(kind STREQUAL "slow")
      set(_files ${_slow})
      set(_label slow)
      set(_timeout 1800)
      set(_cost 50)
      set(_exe auvplan_${m}_slow_tests)
    else()
      set(_files ${_learning})
      set(_label learning)
      set(_timeout 1800)
      set(_cost 50)
      set(_exe auvplan_${m}_learning_tests)
    endif()
    if(NOT _files OR (NOT AUVPLAN_LONG_TESTS AND NOT kind STREQUAL "quick"))
      continue()
    endif()
    add_executable(${_exe} ${_files} ${AUVPLAN_TEST_SUPPORT})
    target_link_libraries(${_exe} PRIVATE auvplan GTest::gtest GTest::gmock GTest::gtest_main nlohmann_json::nlohmann_json)
    target_include_directories(${_exe} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/src)
    target_compile_definitions(${_exe} PRIVATE
      AUVPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}" AUVPLAN_TEST_TMP="${CMAKE_CURRENT_BINARY_DIR}/tmp")
    auvplan_set_warnings(${_exe})
    set_target_properties(${_exe} PROPERTIES UNITY_BUILD ${AUVPLAN_UNITY} UNITY_BUILD_BATCH_SIZE 8)
    # Every test program has the same flags, so the first one's precompiled header serves all.
    if(NOT _pch_owner)
      set(_pch_owner ${_exe})
      auvplan_precompile(${_exe} <gtest/gtest.h> <gmock/gmock.h>)
    else()
      auvplan_reuse_precompiled(${_exe} ${_pch_owner})
    endif()
    if(m STREQUAL "viz" OR m STREQUAL "perception")
      # The colormap test compares against OpenCV's own tables, the gradient test against
      # cv::Sobel.
      target_link_libraries(${_exe} PRIVATE ${OpenCV_LIBS})
      target_include_directories(${_exe} SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
    endif()
    # Every test has a time limit, so a hang fails CI instead of hanging it. The long ones
    # cost more, so ctest -j starts them first instead of ending on one with a core idle.
    gtest_discover_tests(${_exe} PROPERTIES LABELS ${_label} TIMEOUT ${_timeout} COST ${_cost}
      DISCOVERY_TIMEOUT 60)
  endforeach()
endforeach()

if("experiment" IN_LIST AUVPLAN_MODULES)
  add_subdirectory(fuzz)
endif()

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/cli/CMakeLists.txt AND TARGET auvplan_cli)
  add_subdirectory(cli)
endif()
