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
# Multiplies every test timeout: sanitized builds (scripts/sanitize.sh) run several times slower.
set(EVOGRASP_TEST_TIMEOUT_SCALE 1 CACHE STRING "Factor applied to the test timeouts")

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
find_package(urdfdom REQUIRED)
find_package(mujoco REQUIRED)
find_package(SQLite3 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_package(ZLIB REQUIRED)

# Where the project's own built-in hands and objects live in the source tree, and where
# GraspIt!'s shared models sit beside the checkout (tests only; never copied in).
set(EVOGRASP_RESOURCE_DIR "${CMAKE_CURRENT_SOURCE_DIR}/resources")
get_filename_component(EVOGRASP_SHARED_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../shared" ABSOLUTE)

if(EVOGRASP_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
endif()

add_subdirectory(core)
# render (Coin scene graphs, OSMesa offscreen) and ui (Qt) are optional layers above core.
if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/render/CMakeLists.txt")
  add_subdirectory(render)
endif()
option(EVOGRASP_BUILD_GUI "Build the Qt application" ON)
if(EVOGRASP_BUILD_GUI AND EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/ui/CMakeLists.txt")
  add_subdirectory(ui)
endif()
add_subdirectory(app)

if(EVOGRASP_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(EVOGRASP_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()

add_subdirectory(packaging)

# tests/ links evograsp_core only; the render tests also need the scene builders and, to draw
# headless, OSMesa linked directly with the glXGetProcAddress forwarder exported (as for
# evograsp-cli in app/CMakeLists.txt). The CLI render test decodes PNGs with zlib.
foreach(render_test GraspScene_test PngWriter_test OffscreenRenderer_test PopulationRender_test)
  if(TARGET ${render_test})
    target_link_libraries(${render_test} PRIVATE PkgConfig::OSMESA evograsp_render ZLIB::ZLIB)
    set_target_properties(${render_test} PROPERTIES ENABLE_EXPORTS ON)
  endif()
endforeach()
if(TARGET CliRender_test)
  target_link_libraries(CliRender_test PRIVATE ZLIB::ZLIB)
endif()
