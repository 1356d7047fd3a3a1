include(GoogleTest)

# One executable per *_test.cpp, named after the file; the folder groups them by core area.
file(GLOB_RECURSE EVOGRASP_TEST_SOURCES CONFIGURE_DEPENDS
     "${CMAKE_CURRENT_SOURCE_DIR}/unit/*_test.cpp"
     "${CMAKE_CURRENT_SOURCE_DIR}/integration/*_test.cpp")

add_library(evograsp_test_support STATIC support/TestPaths.cpp support/TempDir.cpp)
target_include_directories(evograsp_test_support PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(evograsp_test_support PUBLIC evograsp_core GTest::gtest)
target_compile_definitions(evograsp_test_support PRIVATE
  EVOGRASP_TEST_SHARED_DIR="${EVOGRASP_SHARED_DIR}"
  EVOGRASP_TEST_RESOURCE_DIR="${EVOGRASP_RESOURCE_DIR}"
  EVOGRASP_TEST_CLI="$<TARGET_FILE:evograsp-cli>")

# A shared precompiled header keeps the many small test executables cheap to build.
add_executable(evograsp_test_pch support/pch_main.cpp)
target_link_libraries(evograsp_test_pch PRIVATE evograsp_core evograsp_warnings GTest::gtest
                      GTest::gtest_main)
target_precompile_headers(evograsp_test_pch PRIVATE <gtest/gtest.h> <Eigen/Core> <Eigen/Geometry>
                          <vector> <string> <filesystem> <random>)

math(EXPR evograsp_test_timeout "600 * ${EVOGRASP_TEST_TIMEOUT_SCALE}")
foreach(src ${EVOGRASP_TEST_SOURCES})
  get_filename_component(name "${src}" NAME_WE)
  add_executable(${name} "${src}")
  target_link_libraries(${name} PRIVATE evograsp_test_support evograsp_warnings GTest::gtest_main
                        nlohmann_json::nlohmann_json)
  target_precompile_headers(${name} REUSE_FROM evograsp_test_pch)
  add_dependencies(${name} evograsp-cli)
  if(name STREQUAL "MjcfLoader_test")
    # Checks the loader against MuJoCo's own kinematics.
    target_link_libraries(${name} PRIVATE mujoco::mujoco)
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT ${evograsp_test_timeout})
endforeach()

# scripts/slurm-batch.sh on a single-node Slurm that the test starts itself (root, slurm-wlm);
# skipped, saying why, where Slurm cannot be started.
add_test(NAME slurm.BatchArrayMergesToTheUnshardedGrasps
         COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/slurm/slurm-batch-test.sh"
                 "$<TARGET_FILE:evograsp-cli>" "${PROJECT_SOURCE_DIR}")
set_tests_properties(slurm.BatchArrayMergesToTheUnshardedGrasps PROPERTIES
                     SKIP_RETURN_CODE 77 TIMEOUT ${evograsp_test_timeout})
