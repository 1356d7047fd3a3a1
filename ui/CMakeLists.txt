# The Qt5 desktop layer: widgets, the planner thread, sessions. It drives the same core planner
# classes as evograsp-cli and shows render's GraspScene; no planning logic lives here.
find_package(Qt5 REQUIRED COMPONENTS Widgets OpenGL Charts Test)
find_package(SoQt REQUIRED)

add_library(evograsp_ui STATIC
  CoreGraspActions.cpp
  EigengraspDialog.cpp
  GraspDatabaseDialog.cpp
  Launch.cpp
  LiveFinalGrasps.cpp
  MainWindow.cpp
  ModelChooser.cpp
  PerformanceChart.cpp
  PhysicsPlayback.cpp
  PhysicsTestRunner.cpp
  PlanProgressText.cpp
  PlanRunner.cpp
  PlannerDialog.cpp
  PlannerSettings.cpp
  ProblemLoader.cpp
  Session.cpp
  ValidatedField.cpp)
set_target_properties(evograsp_ui PROPERTIES AUTOMOC ON)
target_include_directories(evograsp_ui PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/..")
target_link_libraries(evograsp_ui
  PUBLIC evograsp_render evograsp_core SoQt::SoQt Qt5::Widgets Qt5::OpenGL Qt5::Charts
         nlohmann_json::nlohmann_json
  PRIVATE evograsp_warnings)

# Line charts to PNG for evograsp-cli compare: Qt Charts alone (no SoQt, no OpenGL widgets), so
# the headless CLI links it without the desktop layer.
add_library(evograsp_plot STATIC ComparisonPlot.cpp)
target_include_directories(evograsp_plot PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/..")
target_link_libraries(evograsp_plot PUBLIC Qt5::Widgets Qt5::Charts PRIVATE evograsp_warnings)

if(EVOGRASP_BUILD_TESTS)
  add_subdirectory(tests)
endif()
