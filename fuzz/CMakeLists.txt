# libFuzzer targets for every file the loaders read. A project of its own, built by
# scripts/fuzz.sh with clang into a separate directory: only the sources the loaders need, with
# -fsanitize=fuzzer,address,undefined, no GUI and no tests.
cmake_minimum_required(VERSION 3.22)
project(EvoGraspFuzz LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "libFuzzer needs clang: configure with -DCMAKE_CXX_COMPILER=clang++")
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Coin REQUIRED)
find_package(assimp REQUIRED)
find_package(tinyxml2 REQUIRED)
find_package(urdfdom REQUIRED)
find_package(mujoco REQUIRED)

get_filename_component(EVOGRASP_ROOT "${CMAKE_CURRENT_SOURCE_DIR}/.." ABSOLUTE)
set(sanitizers -fsanitize=address,undefined -fno-sanitize-recover=undefined
    -fno-omit-frame-pointer)

# The loaders and what they call: io, the models, the kinematics (the exporters') and the
# triangle mesh.
file(GLOB loader_sources CONFIGURE_DEPENDS
     "${EVOGRASP_ROOT}/core/io/*.cpp" "${EVOGRASP_ROOT}/core/model/*.cpp"
     "${EVOGRASP_ROOT}/core/kinematics/*.cpp")
add_library(evograsp_loaders STATIC ${loader_sources}
            "${EVOGRASP_ROOT}/core/geometry/TriangleMesh.cpp"
            "${EVOGRASP_ROOT}/core/geometry/PrimitiveMeshes.cpp")
target_include_directories(evograsp_loaders PUBLIC "${EVOGRASP_ROOT}")
target_compile_options(evograsp_loaders PRIVATE ${sanitizers} -fsanitize=fuzzer-no-link
                       -Wall -Wextra -Wpedantic -Wshadow)
target_compile_definitions(evograsp_loaders PRIVATE
  EVOGRASP_SOURCE_RESOURCE_DIR="${EVOGRASP_ROOT}/resources")
target_link_libraries(evograsp_loaders PUBLIC Eigen3::Eigen Coin::Coin assimp::assimp
                      tinyxml2::tinyxml2 ${urdfdom_LIBRARIES} mujoco::mujoco)
target_include_directories(evograsp_loaders SYSTEM PRIVATE ${urdfdom_INCLUDE_DIRS})

function(evograsp_fuzz_target name source)
  add_executable(${name} ${source})
  target_compile_options(${name} PRIVATE ${sanitizers} -fsanitize=fuzzer -Wall -Wextra)
  target_link_options(${name} PRIVATE ${sanitizers} -fsanitize=fuzzer)
  target_link_libraries(${name} PRIVATE evograsp_loaders)
  target_compile_definitions(${name} PRIVATE
    EVOGRASP_FUZZ_RESOURCE_DIR="${EVOGRASP_ROOT}/resources" ${ARGN})
endfunction()

evograsp_fuzz_target(fuzz_hand_xml hand_xml_fuzz.cpp)
evograsp_fuzz_target(fuzz_object_xml object_xml_fuzz.cpp)
evograsp_fuzz_target(fuzz_eigengrasp_xml eigengrasp_xml_fuzz.cpp)
evograsp_fuzz_target(fuzz_virtual_contact_xml virtual_contact_xml_fuzz.cpp)
evograsp_fuzz_target(fuzz_urdf urdf_fuzz.cpp)
foreach(format off ply stl obj iv)
  evograsp_fuzz_target(fuzz_mesh_${format} mesh_fuzz.cpp EVOGRASP_FUZZ_MESH_EXTENSION=".${format}")
endforeach()
