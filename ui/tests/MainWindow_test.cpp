// The main window end to end: models, planner dialog, worker thread, scene, sessions, errors.
#include <Inventor/draggers/SoTransformerDragger.h>

#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLabel>
#include <QLineEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QScreen>
#include <QSignalSpy>
#include <QSlider>
#include <QStandardItemModel>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTimer>
#include <QtTest>
#include <algorithm>
#include <memory>

#include "TestSupport.h"
#include "core/io/HandLoader.h"
#include "core/io/ObjectLoader.h"
#include "core/io/ResourceLocator.h"
#include "render/GraspScene.h"
#include "ui/EigengraspDialog.h"
#include "ui/GraspActions.h"
#include "ui/MainWindow.h"
#include "ui/PerformanceChart.h"
#include "ui/PlannerDialog.h"
#include "ui/ValidatedField.h"

using namespace evograsp;
using namespace evograsp::ui;

class MainWindowTest : public QObject {
  Q_OBJECT

 private:
  std::unique_ptr<MainWindow> window_;
  QTemporaryDir dir_;

  PlannerDialog& dialog() { return *window_->plannerDialog(); }
  template <typename T>
  T* child(const char* name) {
    return test::namedChild<T>(dialog(), name);
  }
  // The GA's fields are only live while the GA is the chosen planner (evo is the default).
  void chooseGeneticPlanner() {
    auto* planner = child<QComboBox>("plannerType");
    planner->setCurrentIndex(planner->findData("ga"));
  }

  void type(const char* field, const QString& text) {
    test::typeInto(child<QLineEdit>(field), text);
  }
  // The count in "generation 1,071 / 5,000".
  long generationShown() {
    const QString text = child<QLabel>("generationLabel")->text();
    const QStringList words = text.split(' ');
    return words.size() >= 2 ? QString(words[1]).remove(',').toLong() : -1;
  }

 private slots:
  void initTestCase() {
    QVERIFY(dir_.isValid());
    window_ = std::make_unique<MainWindow>();
    window_->show();
    QTRY_VERIFY_WITH_TIMEOUT(window_->viewReady(), 10000);
    dialog().show();
  }

  void loadsHandAndObject() {
    QVERIFY(window_->openProblem("barrett", "glass"));
    QVERIFY(window_->scene() != nullptr);
    QCOMPARE(window_->scene()->linkCount(), window_->problem()->hand().linkCount());
    QVERIFY(window_->windowTitle().contains("glass"));
    // The hand starts above the object, free.
    QVERIFY(!window_->handColliding());
    QVERIFY(!window_->scene()->handColliding());
  }

  void finalGraspIsDisabledUntilTheModuleExists() {
    QVERIFY(!window_->autoGraspAction()->isEnabled());
    QCOMPARE(window_->autoGraspAction()->toolTip(), QString(kNeedsFinalGrasp));
    QVERIFY(!window_->qualityAction()->isEnabled());
    QVERIFY(!window_->qualityLabel()->isEnabled());
    auto* execute = child<QPushButton>("executeGraspButton");
    QVERIFY(!execute->isEnabled());
    QCOMPARE(execute->toolTip(), QString(kNeedsFinalGrasp));
    auto* energy = child<QComboBox>("energy");
    auto* model = qobject_cast<QStandardItemModel*>(energy->model());
    QVERIFY(model && !model->item(1)->isEnabled());
  }

  void refusesInvalidValues() {
    chooseGeneticPlanner();
    auto* start = child<QPushButton>("startButton");
    QVERIFY(start->isEnabled());

    type("pc", "1.5");
    auto* pc = child<ValidatedField>("pc");
    QVERIFY(!pc->valid());
    QVERIFY(!pc->hasAcceptableInput());
    QCOMPARE(pc->reason(), QString("p_c must be within [0, 1]"));
    QCOMPARE(pc->toolTip(), QString("p_c must be within [0, 1]"));
    QVERIFY(pc->styleSheet().contains("red"));
    QCOMPARE(dialog().validationLabel()->text(), QString("p_c must be within [0, 1]"));
    QVERIFY(!start->isEnabled());
    QVERIFY(!dialog().start());

    type("pc", "0.8");
    type("population", "7");
    QCOMPARE(child<ValidatedField>("population")->reason(), QString("n must be even ≥ 2"));
    QVERIFY(!start->isEnabled());

    // Characters that can never form a number are refused at the keyboard.
    type("population", "abc");
    QCOMPARE(child<QLineEdit>("population")->text(), QString());
    type("kSigma", "0");
    QCOMPARE(child<ValidatedField>("kSigma")->reason(), QString("K_σ must be > 0"));
    type("pm", "-0.1");
    QCOMPARE(child<ValidatedField>("pm")->reason(), QString("p_m must be within [0, 1]"));

    QTest::mouseClick(child<QPushButton>("defaultsButton"), Qt::LeftButton);
    QVERIFY(dialog().fieldsValid());
    QVERIFY(start->isEnabled());
    const PlannerSettings s = dialog().settings();
    QCOMPARE(s.genetic.population, 100);
    QCOMPARE(s.genetic.crossover_probability, 0.8);
    QCOMPARE(s.genetic.mutation_probability, 0.1);
    QCOMPARE(s.genetic.alpha, 0.5);
    QCOMPARE(s.genetic.k_sigma, 0.2);
    QCOMPARE(s.generations, 5000L);
    QCOMPARE(child<QLineEdit>("elitists")->text(), QString("2"));
    QVERIFY(child<QLineEdit>("elitists")->isReadOnly());
  }

  void plansTwentyGenerationsAndDrawsThePopulation() {
    const int n = 20;
    chooseGeneticPlanner();
    type("population", QString::number(n));
    type("generations", "20");
    type("seed", "7");
    QVERIFY(dialog().fieldsValid());
    QSignalSpy reports(&dialog(), &PlannerDialog::progressed);
    QSignalSpy finished(&dialog(), &PlannerDialog::planFinished);
    QTest::mouseClick(child<QPushButton>("startButton"), Qt::LeftButton);
    QVERIFY(dialog().running());
    // One plan at a time.
    QVERIFY(!child<QPushButton>("startButton")->isEnabled());
    QVERIFY(!dialog().start());
    QTRY_COMPARE_WITH_TIMEOUT(finished.count(), 1, 120000);
    QVERIFY(!dialog().running());

    const PlanResult& r = *dialog().result();
    QCOMPARE(r.generations, 20L);
    QCOMPARE(generationShown(), 20L);
    // The scene shows the last generation: n individuals and the two elitists in red.
    QCOMPARE(window_->scene()->arrowCount(), n + GeneticParameters::kElitists);
    QCOMPARE(window_->scene()->redArrowCount(), GeneticParameters::kElitists);
    QVERIFY(dialog().bestTable()->rowCount() > 0);
    QCOMPARE(dialog().bestTable()->rowCount(), static_cast<int>(r.best.size()));
    // Named variables with units: Tx mm … θ ° … EG0; angles shown in degrees.
    QTableWidget* table = dialog().bestTable();
    QStringList headers;
    for (int c = 0; c < table->columnCount(); ++c)
      headers << table->horizontalHeaderItem(c)->text();
    QCOMPARE(headers.mid(0, 8),
             QStringList({"#", "energy", "Tx mm", "Ty mm", "Tz mm", "θ °", "φ °", "α °"}));
    QCOMPARE(headers.last(), QString("EG%1").arg(window_->problem()->space().amplitudeCount() - 1));
    QCOMPARE(table->item(0, 5)->text().toDouble(),
             std::round(r.best[0].state[SearchSpace::kTheta] * 180 / M_PI * 10) / 10);
    QVERIFY(dialog().chart()->pointCount() > 0);
    QVERIFY(dialog().chart()->energyNote().contains("lower is better"));
    // Progress in the planner's unit against its limit, the same words in the view's label.
    QCOMPARE(child<QLabel>("generationLabel")->text(), QString("generation 20 / 20"));
    const QString status = child<QLabel>("statusLabel")->text();
    QVERIFY2(status.startsWith("Finished: 20 generations in "), qPrintable(status));
    QVERIFY2(QString::fromStdString(window_->scene()->label()).contains(status),
             qPrintable(QString::fromStdString(window_->scene()->label())));
    QCOMPARE(child<QProgressBar>("runProgress")->value(), 1000);
    // The solid hand ends on the best force-closure final grasp, closed and not colliding.
    const auto closure =
        std::find_if(r.final_grasps.begin(), r.final_grasps.end(),
                     [](const RankedFinalGrasp& g) { return g.grasp.quality.force_closure; });
    QVERIFY2(closure != r.final_grasps.end(), "no final grasp in force closure: pick another seed");
    QVERIFY(window_->handPose().isApprox(closure->grasp.grasp.X_OH, 1e-9));
    QVERIFY(!window_->handColliding());
    QVERIFY(!window_->scene()->handColliding());
    QVERIFY(window_->scene()->contactMarkerCount() > 0);
    QVERIFY(window_->qualityLabel()->text().contains("ε = "));
    // The other final grasps stay as labelled ghosts; the camera frames what was found.
    QCOMPARE(window_->scene()->finalGraspCount(), static_cast<int>(r.final_grasps.size()) - 1);
    QTest::qWait(100);
    const QImage view = window_->grabView();
    const QRgb background = view.pixel(view.width() - 2, view.height() - 2);
    int top = view.height(), bottom = -1;
    for (int y = view.height() / 6; y < view.height(); ++y)  // below the text label
      for (int x = 0; x < view.width(); x += 2)
        if (view.pixel(x, y) != background) {
          top = std::min(top, y);
          bottom = std::max(bottom, y);
        }
    QVERIFY2(
        bottom - top >= view.height() / 2,
        qPrintable(
            QString("the scene spans rows %1-%2 of %3").arg(top).arg(bottom).arg(view.height())));
    // The README's dialog screenshot comes from here (EVOGRASP_SCREENSHOT_DIR=docs).
    if (qEnvironmentVariableIsSet("EVOGRASP_SCREENSHOT_DIR"))
      QVERIFY(dialog().grab().save(qEnvironmentVariable("EVOGRASP_SCREENSHOT_DIR") +
                                   "/planner-dialog.png"));
    // Throttled: at most 30 reports a second, plus the final one.
    QVERIFY(reports.count() >= 1);
    QVERIFY2(reports.count() <= 30.0 * r.seconds + 2,
             qPrintable(QString("%1 reports in %2 s").arg(reports.count()).arg(r.seconds)));
  }

  void selectingABestRowMovesTheHand() {
    const PlanResult& r = *dialog().result();
    QVERIFY(r.best.size() >= 2);
    dialog().bestTable()->selectRow(1);
    // The final grasp's ε and ν do not stay on another placement.
    QCOMPARE(window_->qualityLabel()->text(), QString("ε = —   ν = —"));
    QCOMPARE(window_->scene()->contactMarkerCount(), 0);
    const auto& space = window_->problem()->space();
    const Eigen::Isometry3d expected = space.handPose(r.best[1].state.data());
    QVERIFY(window_->handPose().isApprox(expected, 1e-9));
    // Best-list states are legal pre-grasps.
    QVERIFY(!window_->handColliding());
  }

  void pausesAndStopsMidRunKeepingResults() {
    type("generations", "1000000");
    QSignalSpy finished(&dialog(), &PlannerDialog::planFinished);
    QVERIFY(dialog().start());
    QTRY_VERIFY_WITH_TIMEOUT(generationShown() >= 3, 60000);

    // The curves, the hand and the final grasps follow the run while it goes.
    QVERIFY(dialog().chart()->onlinePointCount() > 0);
    QTRY_VERIFY_WITH_TIMEOUT(window_->scene()->finalGraspCount() > 0, 30000);
    QVERIFY(dialog().running());
    for (const std::string& label : window_->scene()->finalGraspLabels())
      QVERIFY2(label.rfind("ε ", 0) == 0 || label == "no force closure", label.c_str());
    QVERIFY(!window_->handColliding());
    QVERIFY(child<QLabel>("generationLabel")->text().endsWith(" / 1,000,000"));
    QVERIFY(!child<QLabel>("etaLabel")->text().isEmpty());
    QVERIFY(child<QLabel>("rateLabel")->text().endsWith("evaluations/s"));
    QTest::mouseClick(child<QPushButton>("pauseButton"), Qt::LeftButton);
    QCOMPARE(child<QPushButton>("pauseButton")->text(), QString("Resume"));
    QTest::qWait(300);  // a report already queued may still land
    const long paused_at = generationShown();
    QTest::qWait(500);
    QCOMPARE(generationShown(), paused_at);
    QTest::mouseClick(child<QPushButton>("pauseButton"), Qt::LeftButton);
    QTRY_VERIFY_WITH_TIMEOUT(generationShown() > paused_at, 30000);

    QTest::mouseClick(child<QPushButton>("stopButton"), Qt::LeftButton);
    QTRY_COMPARE_WITH_TIMEOUT(finished.count(), 1, 30000);
    QVERIFY(!dialog().running());
    QVERIFY(dialog().result()->stop_reason == StopReason::StopRequested);
    const QString status = child<QLabel>("statusLabel")->text();
    QVERIFY2(status.startsWith("Stopped after ") && status.endsWith("; results kept"),
             qPrintable(status));
    QVERIFY(dialog().bestTable()->rowCount() > 0);
    QVERIFY(child<QPushButton>("startButton")->isEnabled());
  }

  void eigengraspSlidersMoveTheHand() {
    EigengraspDialog& eg = *window_->eigengraspDialog();
    QCOMPARE(eg.sliderCount(), window_->problem()->hand().eigengrasps.count());
    const Eigen::VectorXd before = window_->handDofs();
    QSlider* s = eg.slider(0);
    s->setValue(s->value() < EigengraspDialog::kSteps / 2 ? EigengraspDialog::kSteps : 0);
    QVERIFY(!window_->handDofs().isApprox(before));
  }

  void draggingIntoTheObjectTurnsTheHandRed() {
    SoTransformerDragger* d = window_->dragger();
    d->translation.setValue(0, 0, 0);  // the palm at the object's centre
    QVERIFY(window_->handPose().translation().norm() < 1e-6);
    QVERIFY(window_->handColliding());
    QVERIFY(window_->scene()->handColliding());
    d->translation.setValue(0, 0, 600);
    QVERIFY(!window_->handColliding());
    QVERIFY(!window_->scene()->handColliding());
  }

  void brokenFileShowsAnErrorAndKeepsTheScene() {
    const QString broken = dir_.filePath("broken.xml");
    {
      QFile f(broken);
      QVERIFY(f.open(QIODevice::WriteOnly));
      f.write("<root><material>wood</material><geometryFile>missing.off</geometryFile>");
    }
    render::GraspScene* scene = window_->scene();
    const QString object = window_->objectSpec();
    QString text;
    bool seen = false;
    test::closeNextMessageBox(text, seen);
    QVERIFY(!window_->openObject(broken));
    QVERIFY(seen);
    QVERIFY2(text.contains("broken.xml"), qPrintable(text));
    QCOMPARE(window_->scene(), scene);
    QCOMPARE(window_->objectSpec(), object);

    // A hand that is not there names what is.
    seen = false;
    test::closeNextMessageBox(text, seen);
    QVERIFY(!window_->openHand("no_such_hand"));
    QVERIFY(seen);
    QVERIFY2(text.contains("barrett"), qPrintable(text));
    QCOMPARE(window_->scene(), scene);
  }

  void screenshotIsNotBlank() {
    window_->resetCamera();
    QTest::qWait(200);
    const QString file = dir_.filePath("view.png");
    QVERIFY(window_->saveScreenshot(file));
    QImage image(file);
    QString why;
    QVERIFY2(test::looksRendered(image, &why), qPrintable(why));
  }

  void sessionRoundTrip() {
    const QString file = dir_.filePath("session.json");
    auto* contacts = child<QComboBox>("contacts");
    contacts->setCurrentIndex(contacts->findData("live"));
    QVERIFY(window_->saveSession(file));
    QFile f(file);
    QVERIFY(f.open(QIODevice::ReadOnly));
    const QJsonObject j = QJsonDocument::fromJson(f.readAll()).object();
    for (const char* key : {"hand", "object", "planner", "parameters", "seed", "evaluations",
                            "illegal_repeats", "seconds", "best", "curves"})
      QVERIFY2(j.contains(key), key);
    QCOMPARE(j["planner"].toString(), QString("ga"));
    QCOMPARE(j["hand"].toString(), QString("barrett"));
    QCOMPARE(j["parameters"].toObject()["population"].toInt(), 20);
    const QJsonObject best = j["best"].toArray().first().toObject();
    for (const char* key : {"energy", "state", "pose", "dofs"}) QVERIFY2(best.contains(key), key);
    const int rows = dialog().bestTable()->rowCount();

    QTest::mouseClick(child<QPushButton>("resetButton"), Qt::LeftButton);
    QTest::mouseClick(child<QPushButton>("defaultsButton"), Qt::LeftButton);
    QCOMPARE(dialog().bestTable()->rowCount(), 0);
    QCOMPARE(window_->scene()->arrowCount(), 0);
    QVERIFY(window_->loadSession(file));
    QCOMPARE(dialog().bestTable()->rowCount(), rows);
    QCOMPARE(dialog().settings().genetic.population, 20);
    QCOMPARE(dialog().settings().seed, std::uint64_t{7});
    // The contact mode travels with the session.
    QCOMPARE(j["contacts"].toString(), QString("live"));
    QVERIFY(dialog().settings().contacts == ContactMode::Live);
    contacts->setCurrentIndex(contacts->findData(""));
  }

  // The planner panel sits beside the 3D view, never over it, and fits on the screen.
  void plannerPanelSitsBesideTheView() {
    window_->showPlannerBeside();
    QTest::qWait(50);
    const QRect window = window_->frameGeometry(), panel = dialog().frameGeometry();
    QVERIFY2(!window.intersects(panel), qPrintable(QString("window %1,%2 %3x%4, panel %5,%6 %7x%8")
                                                       .arg(window.x())
                                                       .arg(window.y())
                                                       .arg(window.width())
                                                       .arg(window.height())
                                                       .arg(panel.x())
                                                       .arg(panel.y())
                                                       .arg(panel.width())
                                                       .arg(panel.height())));
    QVERIFY(panel.height() <= window_->screen()->availableGeometry().height());
  }

  // Threads default to every core, and the last Start's settings come back in a new dialog.
  void settingsPersistAndThreadsUseEveryCore() {
    PlannerDialog fresh;
    QCOMPARE(fresh.settings().generations, 1000000L);  // the pause test's last Start
    fresh.restoreThesisDefaults();
    QCOMPARE(fresh.settings().threads, 0);
    QCOMPARE(fresh.settings().generations, kThesisGenerations);
  }

  void loadingDuringARunAsksAndNoKeepsTheRun() {
    type("generations", "1000000");
    QVERIFY(dialog().start());
    QTRY_VERIFY_WITH_TIMEOUT(generationShown() >= 2, 60000);
    int asked = 0;
    window_->setConfirmer([&](const QString&, const QString&) {
      ++asked;
      return false;
    });
    QVERIFY(!window_->openProblem("barrett", "mug"));
    QVERIFY(!window_->openProblemInBackground("barrett", "mug"));
    QCOMPARE(asked, 2);
    QVERIFY(dialog().running());
    QVERIFY(window_->windowTitle().contains("glass"));
    const long before = generationShown();
    QTRY_VERIFY_WITH_TIMEOUT(generationShown() > before, 30000);
    // "Yes" stops the run (its results reach the best list) and loads.
    window_->setConfirmer([&](const QString&, const QString&) {
      ++asked;
      return true;
    });
    QSignalSpy finished(&dialog(), &PlannerDialog::planFinished);
    QVERIFY(window_->openProblem("barrett", "glass"));
    QCOMPARE(asked, 3);
    QVERIFY(!dialog().running());
    QCOMPARE(finished.count(), 1);
    window_->restoreDefaultConfirmer();
  }

  void closingWhileRunningEndsTheThread() {
    type("generations", "1000000");
    QVERIFY(dialog().start());
    QTRY_VERIFY_WITH_TIMEOUT(generationShown() >= 2, 60000);
    window_->close();
    QVERIFY(!dialog().running());
    QVERIFY(dialog().bestTable()->rowCount() > 0);
  }

  void noLegalStateReportsThePlannersError() {
    // Every state puts the palm inside the glass: the GA cannot even start, and must say so.
    const auto resources = io::ResourceLocator::fromEnvironment();
    HandModel hand = io::loadHand(resources.hand("barrett"));
    ObjectModel object = io::loadObject(resources.object("glass"));
    GraspProblemOptions options;
    SearchSpace space = SearchSpace::forHand(hand);
    for (int i : {SearchSpace::kTx, SearchSpace::kTy, SearchSpace::kTz}) space.setRange(i, -1, 1);
    options.space = space;
    auto problem =
        std::make_shared<const GraspProblem>(std::move(hand), std::move(object), options);

    PlannerDialog standalone;
    standalone.setProblem(problem);
    QSignalSpy failed(&standalone, &PlannerDialog::planFailed);
    QVERIFY(standalone.start());
    QTRY_COMPARE_WITH_TIMEOUT(failed.count(), 1, 120000);
    QVERIFY(!standalone.running());
    const QString message = failed.first().first().toString();
    QVERIFY2(message.contains("no legal state"), qPrintable(message));
    QVERIFY(standalone.statusLabel()->text().contains("no legal state"));
    QCOMPARE(standalone.bestTable()->rowCount(), 0);
  }

  // Last: a new problem clears the plan results the tests above read.
  void loadsInTheBackgroundWhileTheWindowStaysResponsive() {
    // A problem that is not the current one, so the load really builds something.
    QSignalSpy ready(window_.get(), &MainWindow::problemReady);
    QVERIFY(window_->openProblemInBackground("barrett", "bottle"));
    QVERIFY(window_->loading());
    QVERIFY(!window_->openProblemInBackground("barrett", "mug"));  // one load at a time
    QVERIFY(!window_->findChild<QWidget*>("loadProgress")->isHidden());
    // The event loop runs meanwhile: a timer fires before the models are in.
    bool ticked = false;
    QTimer::singleShot(0, [&] { ticked = true; });
    QTRY_VERIFY_WITH_TIMEOUT(ticked, 2000);
    QVERIFY(ready.wait(120000) || ready.count() == 1);
    QCOMPARE(ready.count(), 1);
    QVERIFY(!window_->loading());
    QVERIFY(window_->windowTitle().contains("bottle"));
    QCOMPARE(window_->objectSpec(), QString("bottle"));
    QVERIFY(window_->findChild<QWidget*>("loadProgress")->isHidden());

    // A failing load is a message, not a crash, and keeps what was shown.
    QSignalSpy failed(window_.get(), &MainWindow::problemFailed);
    render::GraspScene* scene = window_->scene();
    QString text;
    bool seen = false;
    test::closeNextMessageBox(text, seen);
    QVERIFY(window_->openProblemInBackground("no_such_hand", "bottle"));
    QVERIFY(failed.wait(30000) || failed.count() == 1);
    QTRY_VERIFY_WITH_TIMEOUT(seen, 5000);
    QVERIFY2(text.contains("no_such_hand"), qPrintable(text));
    QCOMPARE(window_->scene(), scene);
  }

  void cleanupTestCase() { window_.reset(); }
};

int main(int argc, char** argv) {
  test::isolateSettings();
  QApplication app(argc, argv);
  MainWindowTest t;
  return QTest::qExec(&t, argc, argv);
}

#include "MainWindow_test.moc"
