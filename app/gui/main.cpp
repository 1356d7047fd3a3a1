// evograsp: the desktop application. Thin: options, the window, the scripted steps.
#include <QApplication>
#include <chrono>
#include <iostream>

#include "ui/CoreGraspActions.h"
#include "ui/Launch.h"
#include "ui/MainWindow.h"

int main(int argc, char** argv) {
  const auto started = std::chrono::steady_clock::now();
  const auto elapsed = [started] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  };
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
  // Timings on stderr, for the start-up benchmark (bench/gui_startup.sh).
  QObject::connect(&window, &evograsp::ui::MainWindow::firstShown, &app, [&] {
    std::cerr << "evograsp: window shown after " << elapsed() << " s\n";
    if (options.quit_after_show) QApplication::exit(0);
  });
  bool first_load = true;
  QObject::connect(&window, &evograsp::ui::MainWindow::problemReady, &app, [&] {
    if (first_load) std::cerr << "evograsp: models loaded after " << elapsed() << " s\n";
    first_load = false;
  });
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
  return options.quit && !options.quit_after_show ? exit_code : loop;
}
