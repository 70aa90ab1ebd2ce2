cmake_minimum_required(VERSION 3.20)
project(auvplan VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(AUVPLAN_WERROR "Treat warnings as errors" OFF)
option(AUVPLAN_BUILD_TESTS "Build the tests" ON)
# Off, only the quick suite (label unit) is built: what the sanitizer builds of CI run.
option(AUVPLAN_LONG_TESTS "Build the long tests too (labels slow and learning)" ON)
option(AUVPLAN_BUILD_APPS "Build the auvplan CLI" ON)
option(AUVPLAN_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(AUVPLAN_NATIVE "Optimise for the build machine's CPU (-march=native)" ON)
set(AUVPLAN_SANITIZE "" CACHE STRING "Sanitizers to build with, e.g. address;undefined")
# Off, the fuzz targets (tests/fuzz) still build, with a corpus-replay driver, and CI runs
# them; on, they link libFuzzer for real fuzzing (clang only; see docs/FUZZING.md).
option(AUVPLAN_FUZZ "Build the fuzz targets with libFuzzer (clang)" OFF)
# Each test program and the CLI compile as unity translation units of up to 8 files (the
# library does not): GoogleTest, gmock, CLI11 and Eigen are then parsed and instantiated
# once per batch instead of once per file, 2-3 times less compile time for the tests.
# Off recompiles only the edited file, for a developer iterating on one test.
option(AUVPLAN_UNITY "Compile the tests and the CLI as unity batches" ON)
# Modules in dependency order. A developer may build a prefix of this list while
# other modules are still in pieces; the default builds everything.
set(AUVPLAN_ALL_MODULES core dynamics thrusters world channel vision perception reward nn rl env eval viz io runs experiment)
set(AUVPLAN_ONLY_MODULES "" CACHE STRING "Build only these modules, a prefix of the list above (developer option; empty = all)")
if(AUVPLAN_ONLY_MODULES)
  set(AUVPLAN_MODULES ${AUVPLAN_ONLY_MODULES})
else()
  set(AUVPLAN_MODULES ${AUVPLAN_ALL_MODULES})
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(AuvplanWarnings)
include(AuvplanPch)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(fcl 0.7 REQUIRED)
find_package(NLopt 2.7 REQUIRED)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs calib3d videoio)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

# ---- the library -----------------------------------------------------------
set(AUVPLAN_SOURCES)
foreach(m IN LISTS AUVPLAN_MODULES)
  file(GLOB _src CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/${m}/*.cpp)
  list(APPEND AUVPLAN_SOURCES ${_src})
endforeach()

add_library(auvplan ${AUVPLAN_SOURCES})
add_library(auvplan::auvplan ALIAS auvplan)
target_include_directories(auvplan
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(auvplan
  PUBLIC Eigen3::Eigen
  PRIVATE fcl NLopt::nlopt ${OpenCV_LIBS} yaml-cpp nlohmann_json::nlohmann_json)
target_include_directories(auvplan SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
set_target_properties(auvplan PROPERTIES POSITION_INDEPENDENT_CODE ON)
# OpenCV drags in ~240 shared libraries; a program that uses no OpenCV-backed
# part of the library should not pay their load time (about 1 s per process).
target_link_options(auvplan INTERFACE $<$<CXX_COMPILER_ID:GNU,Clang>:LINKER:--as-needed>)
auvplan_set_warnings(auvplan)
auvplan_set_optimisation(auvplan)
auvplan_precompile(auvplan)
if(AUVPLAN_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "AUVPLAN_FUZZ=ON needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
  endif()
  # Coverage for libFuzzer's guidance in the library; the targets link the fuzzer itself.
  target_compile_options(auvplan PRIVATE -fsanitize=fuzzer-no-link)
endif()
# On AVX-512 machines GCC 12 also reports a false -Wuninitialized (not only the "maybe" one
# AuvplanWarnings turns off) inside its own avx512fintrin.h where Eigen's JacobiSVD of the
# 4x6 allocation matrix is inlined (GCC bug 105593); only these two files do that.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  set_source_files_properties(src/thrusters/thruster_allocator.cpp src/thrusters/thruster_layout.cpp
    PROPERTIES COMPILE_OPTIONS -Wno-uninitialized)
endif()
# The renderer's ray casts take a square root per pixel in loops that must vectorise; with errno
# set on a negative argument (never read here; the argument is clamped at 0 anyway) GCC and
# Clang keep a scalar call per pixel. IEEE sqrt is correctly rounded either way.
set_source_files_properties(src/perception/render.cpp PROPERTIES COMPILE_OPTIONS -fno-math-errno)

# ---- CLI, tests, benchmarks ------------------------------------------------
# The CLI needs every module up to `experiment` (its last command).
if(AUVPLAN_BUILD_APPS AND "experiment" IN_LIST AUVPLAN_MODULES)
  add_subdirectory(apps)
endif()
if(AUVPLAN_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(AUVPLAN_BUILD_BENCH)
  add_subdirectory(bench)
endif()

# ---- install and export ----------------------------------------------------
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
install(TARGETS auvplan EXPORT auvplanTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/auvplan DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT auvplanTargets NAMESPACE auvplan:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/auvplan)
configure_package_config_file(cmake/auvplanConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/auvplanConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/auvplan)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/auvplanConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/auvplanConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/auvplanConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/auvplan)

# ---- the Python module (README, "From Python") -------------------------------
add_subdirectory(python)
