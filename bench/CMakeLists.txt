# Google Benchmark targets, one per bench_*.cpp. Speed is measured here, never asserted in tests.
file(GLOB EVOGRASP_BENCH_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp")
foreach(src ${EVOGRASP_BENCH_SOURCES})
  get_filename_component(name "${src}" NAME_WE)
  add_executable(${name} "${src}")
  target_link_libraries(${name} PRIVATE evograsp_core evograsp_warnings benchmark::benchmark)
  # Header-only fixtures shared with the tests (support/*.h), no test library.
  target_include_directories(${name} PRIVATE "${PROJECT_SOURCE_DIR}/tests")
  target_compile_definitions(${name} PRIVATE EVOGRASP_BENCH_SHARED_DIR="${EVOGRASP_SHARED_DIR}"
                             EVOGRASP_BENCH_RESOURCE_DIR="${EVOGRASP_RESOURCE_DIR}")
endforeach()
