cmake_minimum_required(VERSION 3.22)
project(EvoGrasp VERSION 0.1.0 LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

option(EVOGRASP_BUILD_TESTS "Build the GoogleTest suites" ON)
option(EVOGRASP_BUILD_BENCHMARKS "Build the Google Benchmark targets" ON)
option(EVOGRASP_WERROR "Treat warnings as errors" OFF)

# Warnings for our own code only; third-party headers come in as SYSTEM includes.
add_library(evograsp_warnings INTERFACE)
target_compile_options(evograsp_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow
                       -Wnon-virtual-dtor -Wcast-align -Woverloaded-virtual)
if(EVOGRASP_WERROR)
  target_compile_options(evograsp_warnings INTERFACE -Werror)
endif()

find_package(Threads REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Coin REQUIRED)
find_package(assimp REQUIRED)
find_package(fcl REQUIRED)
find_package(Qhull REQUIRED)
find_package(tinyxml2 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

# Where the project's own built-in hands and objects live in the source tree, and where
# GraspIt!'s shared models sit beside the checkout (tests only; never copied in).
set(EVOGRASP_RESOURCE_DIR "${CMAKE_CURRENT_SOURCE_DIR}/resources")
get_filename_component(EVOGRASP_SHARED_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../shared" ABSOLUTE)

add_subdirectory(core)
add_subdirectory(app)

if(EVOGRASP_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(EVOGRASP_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()

add_subdirectory(packaging)
