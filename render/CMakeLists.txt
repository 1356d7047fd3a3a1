# Coin3D scene graphs built from core data, and offscreen rendering through OSMesa. No Qt here:
# the GUI and the headless CLI both build on this layer, and core never depends on it.
add_library(evograsp_render STATIC
  CoinInit.cpp
  GraspScene.cpp
  OffscreenRenderer.cpp
  OsMesaContext.cpp
  PngWriter.cpp)
target_include_directories(evograsp_render PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/..")
target_link_libraries(evograsp_render
  PUBLIC evograsp_core Coin::Coin
  PRIVATE evograsp_warnings PkgConfig::OSMESA ZLIB::ZLIB)
