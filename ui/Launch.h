#pragma once

#include <QObject>
#include <QString>
#include <QStringList>
#include <optional>

namespace evograsp::ui {

class MainWindow;

// `evograsp [--hand H] [--object O] [--plan] [--generations G] [--screenshot FILE] [--quit]`.
struct LaunchOptions {
  QString hand = QStringLiteral("barrett");
  QString object = QStringLiteral("glass");
  bool plan = false;
  std::optional<long> generations;  // replaces the thesis's 5000 in the dialog
  QString screenshot;
  bool quit = false;
  // Exit as soon as the window is first shown (for measuring how fast it appears).
  bool quit_after_show = false;
};

// Returns an error message (empty on success). `arguments` includes the program name.
QString parseLaunchOptions(const QStringList& arguments, LaunchOptions& options);
QString launchUsage();

// Carries out the scripted part of a launch on a shown window: load, optionally plan and take
// a screenshot, then quit or hand the window to the user. While it runs, errors go to stderr
// and make the exit code non-zero instead of opening message boxes nobody would close.
class ScriptedLaunch final : public QObject {
  Q_OBJECT

 public:
  ScriptedLaunch(MainWindow& window, LaunchOptions options, QObject* parent = nullptr);

  // Starts loading the models in the background; false when it cannot start. A load that
  // fails ends the launch with done(1) (the error is already on stderr).
  bool load();
  // After show(): once the models are in, the plan, the screenshot, then done().
  void run();

 signals:
  // Emitted once; with options.quit the application should exit with this code.
  void done(int exit_code);

 private:
  void proceed();
  void afterPlan();
  void finish(int exit_code);
  void whenViewReady(std::function<void()> next);

  MainWindow& window_;
  LaunchOptions options_;
  bool failed_ = false;
  bool finished_ = false;
  bool loaded_ = false;
  bool run_requested_ = false;
  bool proceeded_ = false;
};

}  // namespace evograsp::ui
