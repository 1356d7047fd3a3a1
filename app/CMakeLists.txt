# evograsp-cli: the headless scripting surface. Thin: parses arguments, calls core, prints JSON.
file(GLOB EVOGRASP_CLI_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp")
add_executable(evograsp-cli ${EVOGRASP_CLI_SOURCES})
target_link_libraries(evograsp-cli PRIVATE evograsp_core evograsp_warnings
                      nlohmann_json::nlohmann_json)
target_precompile_headers(evograsp-cli PRIVATE <nlohmann/json.hpp> <Eigen/Core> <Eigen/Geometry>)
install(TARGETS evograsp-cli RUNTIME DESTINATION bin)

# Headless rendering (evograsp-cli render). OSMesa comes first and directly, ahead of the
# libOpenGL that Coin drags in, or its GL entry points lose and rendering crashes; the exported
# glXGetProcAddress forwarder (render/OsMesaContext.cpp) keeps Coin's extension look-ups on
# OSMesa too.
target_link_libraries(evograsp-cli PRIVATE PkgConfig::OSMESA evograsp_render)
set_target_properties(evograsp-cli PROPERTIES ENABLE_EXPORTS ON)

# compare's default pairs: GraspIt!'s models beside the source tree (see ComparePairs.cpp).
target_compile_definitions(evograsp-cli PRIVATE EVOGRASP_CLI_SHARED_DIR="${EVOGRASP_SHARED_DIR}"
                           EVOGRASP_VERSION="${PROJECT_VERSION}")
# compare's plots (Qt Charts, offscreen). Linked after OSMesa, which must stay first (above).
# Without the Qt layer compare writes its tables and no plots.
if(TARGET evograsp_plot)
  target_link_libraries(evograsp-cli PRIVATE evograsp_plot)
  target_compile_definitions(evograsp-cli PRIVATE EVOGRASP_CLI_PLOTS)
endif()

# evograsp: the desktop application (Qt5 + SoQt), only when the ui layer is in the tree.
if(TARGET evograsp_ui)
  add_executable(evograsp gui/main.cpp)
  target_link_libraries(evograsp PRIVATE evograsp_ui evograsp_warnings)
  # evograsp_render also carries the OSMesa offscreen path for the CLI; the GUI renders through
  # GLX and must not load libOSMesa (it breaks libGL), so unused libraries are dropped.
  target_link_options(evograsp PRIVATE "LINKER:--as-needed")
  install(TARGETS evograsp RUNTIME DESTINATION bin)
endif()
