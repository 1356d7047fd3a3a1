#include "ui/Launch.h"

#include <QCommandLineParser>
#include <QLabel>
#include <QTimer>
#include <iostream>

#include "ui/MainWindow.h"
#include "ui/PlannerDialog.h"

namespace evograsp::ui {

namespace {
void configure(QCommandLineParser& p) {
  p.setApplicationDescription(
      "EvoGrasp: GA grasp planning for GraspIt! hands and objects.\n"
      "Hands and objects are built-in names (barrett, human; glass, bottle, mug, spray_bottle) "
      "or files (GraspIt! XML, OBJ, STL, PLY, OFF, glTF, Inventor, VRML).");
  p.addHelpOption();
  p.addOption({"hand", "Hand to load (default barrett).", "H", "barrett"});
  p.addOption({"object", "Object to load (default glass).", "O", "glass"});
  p.addOption({"plan", "Plan at once with the thesis defaults."});
  p.addOption({"generations", "GA generations instead of the thesis's 5000.", "G"});
  p.addOption({"screenshot", "Save the 3D view as PNG (after planning, with --plan).", "FILE"});
  p.addOption({"quit", "Exit when the scripted steps are done."});
  p.addOption(
      {"quit-after-show", "Exit as soon as the window is shown (prints how long that took)."});
}
}  // namespace

QString launchUsage() {
  QCommandLineParser p;
  configure(p);
  return p.helpText();
}

QString parseLaunchOptions(const QStringList& arguments, LaunchOptions& o) {
  QCommandLineParser p;
  configure(p);
  if (!p.parse(arguments)) return p.errorText();
  if (!p.positionalArguments().isEmpty())
    return QStringLiteral("unexpected argument '%1'").arg(p.positionalArguments().first());
  if (p.isSet("help")) return QStringLiteral("help");
  o.hand = p.value("hand");
  o.object = p.value("object");
  o.plan = p.isSet("plan");
  o.quit = p.isSet("quit");
  o.quit_after_show = p.isSet("quit-after-show");
  o.screenshot = p.value("screenshot");
  if (p.isSet("generations")) {
    bool ok = false;
    const long g = p.value("generations").toLong(&ok);
    if (!ok || g < 1)
      return QStringLiteral("--generations must be a positive integer, got '%1'")
          .arg(p.value("generations"));
    o.generations = g;
  }
  return {};
}

ScriptedLaunch::ScriptedLaunch(MainWindow& window, LaunchOptions options, QObject* parent)
    : QObject(parent), window_(window), options_(std::move(options)) {
  window_.setErrorReporter([this](const QString& title, const QString& message) {
    std::cerr << "evograsp: " << title.toStdString() << ": " << message.toStdString() << "\n";
    failed_ = true;
  });
}

bool ScriptedLaunch::load() {
  connect(&window_, &MainWindow::problemReady, this, [this] {
    loaded_ = true;
    if (run_requested_) proceed();
  });
  connect(&window_, &MainWindow::problemFailed, this, [this] {
    if (!loaded_) finish(1);
  });
  return window_.openProblemInBackground(options_.hand, options_.object);
}

void ScriptedLaunch::whenViewReady(std::function<void()> next) {
  if (window_.viewReady()) {
    next();
    return;
  }
  QTimer::singleShot(20, this, [this, next] { whenViewReady(next); });
}

void ScriptedLaunch::run() {
  run_requested_ = true;
  if (loaded_) proceed();
}

void ScriptedLaunch::proceed() {
  if (proceeded_ || finished_) return;
  proceeded_ = true;
  PlannerDialog& dialog = *window_.plannerDialog();
  if (options_.generations) {
    PlannerSettings s = dialog.settings();
    s.generations = *options_.generations;
    dialog.setSettings(s);
  }
  if (!options_.plan) {
    whenViewReady([this] { afterPlan(); });
    return;
  }
  connect(&dialog, &PlannerDialog::planFinished, this, [this](const PlanResult& r) {
    std::cerr << "evograsp: " << r.planner << " " << toString(r.stop_reason) << " after "
              << r.generations << " generations, " << r.evaluations << " evaluations, " << r.seconds
              << " s, best "
              << (r.best.empty() ? std::numeric_limits<double>::infinity() : r.best[0].energy)
              << "\n";
    whenViewReady([this] { afterPlan(); });
  });
  connect(&dialog, &PlannerDialog::planFailed, this, [this] { finish(1); });
  whenViewReady([this, &dialog] {
    if (!dialog.start()) {
      std::cerr << "evograsp: cannot start the planner: "
                << dialog.statusLabel()->text().toStdString() << "\n";
      finish(1);
    }
  });
}

void ScriptedLaunch::afterPlan() {
  if (options_.screenshot.isEmpty()) {
    finish(failed_ ? 1 : 0);
    return;
  }
  // Fit the view to where the plan left the hand and the population, then give the viewer an
  // event-loop turn to draw them.
  window_.resetCamera();
  QTimer::singleShot(100, this, [this] {
    const bool saved = window_.saveScreenshot(options_.screenshot);
    if (saved) std::cerr << "evograsp: wrote " << options_.screenshot.toStdString() << "\n";
    finish(saved && !failed_ ? 0 : 1);
  });
}

void ScriptedLaunch::finish(int exit_code) {
  if (finished_) return;
  finished_ = true;
  if (exit_code != 0) failed_ = true;
  // From here on the user is at the controls: errors are message boxes again.
  if (!options_.quit) window_.restoreDefaultErrorReporter();
  emit done(exit_code);
}

}  // namespace evograsp::ui
