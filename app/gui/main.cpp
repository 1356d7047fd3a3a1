// evograsp: the desktop application. Thin: options, the window, the scripted steps.
#include <QApplication>
#include <iostream>

#include "ui/CoreGraspActions.h"
#include "ui/Launch.h"
#include "ui/MainWindow.h"

int main(int argc, char** argv) {
  QApplication app(argc, argv);
  QApplication::setOrganizationName("EvoGrasp");
  QApplication::setApplicationName("evograsp");

  evograsp::ui::LaunchOptions options;
  if (const QString error = evograsp::ui::parseLaunchOptions(app.arguments(), options);
      !error.isEmpty()) {
    if (error == "help") {
      std::cout << evograsp::ui::launchUsage().toStdString();
      return 0;
    }
    std::cerr << "evograsp: " << error.toStdString() << "\n"
              << evograsp::ui::launchUsage().toStdString();
    return 2;
  }

  evograsp::ui::MainWindow window(std::make_unique<evograsp::ui::CoreGraspActions>());
  evograsp::ui::ScriptedLaunch launch(window, options);
  if (!launch.load()) return 1;
  int exit_code = 0;
  QObject::connect(&launch, &evograsp::ui::ScriptedLaunch::done, &app, [&](int code) {
    exit_code = code;
    if (options.quit) {
      window.close();
      QApplication::exit(code);
    }
  });
  window.show();
  launch.run();
  const int loop = QApplication::exec();
  return options.quit ? exit_code : loop;
}
