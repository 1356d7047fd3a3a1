# The engine: no Qt, no OpenGL. Coin is linked privately and used only by io/ (Inventor/VRML).
file(GLOB_RECURSE EVOGRASP_CORE_SOURCES CONFIGURE_DEPENDS
     "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
add_library(evograsp_core STATIC ${EVOGRASP_CORE_SOURCES})
target_include_directories(evograsp_core PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/..")
target_link_libraries(evograsp_core
  PUBLIC Eigen3::Eigen Threads::Threads nlohmann_json::nlohmann_json
  PRIVATE evograsp_warnings Coin::Coin assimp::assimp fcl Qhull::qhull_r tinyxml2::tinyxml2
          ${urdfdom_LIBRARIES} mujoco::mujoco SQLite::SQLite3)
# urdfdom's headers only reach io/Urdf*, its seam; SQLite's store/Sqlite; MuJoCo's io/Mjcf* (and
# the physics check).
target_include_directories(evograsp_core SYSTEM PRIVATE ${urdfdom_INCLUDE_DIRS})
target_compile_definitions(evograsp_core PRIVATE
  EVOGRASP_SOURCE_RESOURCE_DIR="${EVOGRASP_RESOURCE_DIR}")
target_precompile_headers(evograsp_core PRIVATE
  <Eigen/Core> <Eigen/Geometry> <vector> <string> <memory> <stdexcept>)
