# A project of its own that uses an installed auvplan, as a user's would.
cmake_minimum_required(VERSION 3.20)
project(auvplan_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(auvplan REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE auvplan::auvplan)
