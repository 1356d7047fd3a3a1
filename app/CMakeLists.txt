# evograsp-cli: the headless scripting surface. Thin: parses arguments, calls core, prints JSON.
file(GLOB EVOGRASP_CLI_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp")
add_executable(evograsp-cli ${EVOGRASP_CLI_SOURCES})
target_link_libraries(evograsp-cli PRIVATE evograsp_core evograsp_warnings
                      nlohmann_json::nlohmann_json)
target_precompile_headers(evograsp-cli PRIVATE <nlohmann/json.hpp> <Eigen/Core> <Eigen/Geometry>)
install(TARGETS evograsp-cli RUNTIME DESTINATION bin)
