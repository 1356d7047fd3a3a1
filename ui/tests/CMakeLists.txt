# QTest suites of the GUI. Each runs through run-gui-test.sh (Xvfb when DISPLAY is unset,
# always under a timeout). They share one lock: parallel `xvfb-run -a` can race for a display.
set(EVOGRASP_GUI_TEST_RUNNER "${CMAKE_CURRENT_SOURCE_DIR}/run-gui-test.sh")

math(EXPR evograsp_gui_run_timeout "300 * ${EVOGRASP_TEST_TIMEOUT_SCALE}")
math(EXPR evograsp_gui_test_timeout "${evograsp_gui_run_timeout} + 20")

function(evograsp_gui_test name)
  add_executable(${name} ${name}.cpp TestSupport.cpp)
  set_target_properties(${name} PROPERTIES AUTOMOC ON)
  target_link_libraries(${name} PRIVATE evograsp_ui Qt5::Test evograsp_warnings)
  target_link_options(${name} PRIVATE "LINKER:--as-needed")  # no OSMesa next to GLX
  target_compile_definitions(${name} PRIVATE EVOGRASP_GUI_EXE="$<TARGET_FILE:evograsp>"
                             EVOGRASP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(${name} evograsp)
  add_test(NAME ui.${name} COMMAND "${EVOGRASP_GUI_TEST_RUNNER}" "$<TARGET_FILE:${name}>")
  set_tests_properties(ui.${name} PROPERTIES TIMEOUT ${evograsp_gui_test_timeout} RESOURCE_LOCK xvfb
                       ENVIRONMENT "EVOGRASP_GUI_TEST_TIMEOUT=${evograsp_gui_run_timeout}")
endfunction()

evograsp_gui_test(MainWindow_test)
evograsp_gui_test(Launch_test)
evograsp_gui_test(FinalGraspGui_test)
evograsp_gui_test(PlannerDialogContacts_test)
target_compile_definitions(PlannerDialogContacts_test PRIVATE
                           EVOGRASP_TEST_RESOURCES="${EVOGRASP_RESOURCE_DIR}")
