// The final-grasp side of the main window, with the real core/grasp behind it: Auto grasp from a
// placement, Execute grasp from a planned pre-grasp, and the ε/ν they show. Every number the UI
// shows is checked against core's evaluateFinalGrasp run here on the same input.
#include <QAction>
#include <QApplication>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QPushButton>
#include <QSignalSpy>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QtTest>
#include <cmath>
#include <memory>

#include "TestSupport.h"
#include "core/grasp/FinalGrasp.h"
#include "core/store/GraspDatabase.h"
#include "render/GraspScene.h"
#include "ui/CoreGraspActions.h"
#include "ui/GraspDatabaseDialog.h"
#include "ui/MainWindow.h"
#include "ui/PhysicsPlayback.h"
#include "ui/PlannerDialog.h"

using namespace evograsp;
using namespace evograsp::ui;

namespace {

// What the window must say for a final grasp that core computed independently.
QString expectedQuality(const evograsp::FinalGrasp& f) {
  if (!f.quality.force_closure) return "no force closure";
  return QString("ε = %1   ν = %2")
      .arg(f.quality.epsilon, 0, 'g', 4)
      .arg(f.quality.volume, 0, 'g', 4);
}

evograsp::FinalGrasp coreFinalGrasp(const GraspProblem& problem, const Eigen::Isometry3d& X_OH,
                                    const Eigen::VectorXd& dofs, bool approach) {
  FinalGraspOptions options;
  options.execution.approach = approach;
  EvaluationScratch scratch(problem);
  GraspWrenchSpace wrench_space;
  return evaluateFinalGrasp(problem, X_OH, dofs, options, scratch, wrench_space);
}

}  // namespace

class FinalGraspGuiTest : public QObject {
  Q_OBJECT

 private:
  std::unique_ptr<MainWindow> window_;

  PlannerDialog& dialog() { return *window_->plannerDialog(); }
  template <typename T>
  T* child(const char* name) {
    return test::namedChild<T>(dialog(), name);
  }
  void type(const char* field, const QString& text) {
    test::typeInto(child<QLineEdit>(field), text);
  }

 private slots:
  void initTestCase() {
    window_ = std::make_unique<MainWindow>(std::make_unique<CoreGraspActions>());
    window_->show();
    QTRY_VERIFY_WITH_TIMEOUT(window_->viewReady(), 10000);
    QVERIFY(window_->openProblem("barrett", "glass"));
    dialog().show();
  }

  void finalGraspActionsAreEnabled() {
    QVERIFY(window_->autoGraspAction()->isEnabled());
    QVERIFY(window_->qualityLabel()->isEnabled());
    QVERIFY(window_->qualityLabel()->isVisible());
    // Enabled once a best-list row is selected; nothing is planned yet.
    QVERIFY(!child<QPushButton>("executeGraspButton")->isEnabled());
  }

  void autoGraspAroundTheGlassShowsItsQuality() {
    // Palm facing the glass from +x, its approach axis (+z of the hand) pointing at the axis of
    // the glass, 52.5 mm from its wall: the fingers wrap it, a force-closure grasp.
    Eigen::Isometry3d X_OH = Eigen::Isometry3d::Identity();
    X_OH.linear() = Eigen::AngleAxisd(-M_PI / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();
    X_OH.translation() = Eigen::Vector3d(90, 0, 0);
    const Eigen::VectorXd open = Eigen::VectorXd::Zero(window_->problem()->hand().dofCount());
    window_->setHandPose(X_OH, open);
    QVERIFY(!window_->handColliding());

    window_->autoGraspAction()->trigger();
    // Auto grasp closes in place, as GraspIt!'s does.
    const evograsp::FinalGrasp f = coreFinalGrasp(*window_->problem(), X_OH, open, false);
    QCOMPARE(window_->qualityLabel()->text(), expectedQuality(f));
    QCOMPARE(window_->scene()->contactMarkerCount(), static_cast<int>(f.contacts.size()));
    QVERIFY(window_->handPose().isApprox(f.grasp.X_OH, 1e-9));
    QVERIFY(window_->handDofs().isApprox(f.grasp.dofs, 1e-12));
    // The fingers moved and the label in the view carries the same numbers.
    QVERIFY((window_->handDofs() - open).norm() > 0.1);
    const QString scene_label = QString::fromStdString(window_->scene()->label());
    QVERIFY2(scene_label.contains(expectedQuality(f)), qPrintable(scene_label));

    // With the approach the palm first moves ≤ 50 mm towards the glass: a firmer grasp, and
    // force closure with positive ε and ν (what the label must then read).
    const evograsp::FinalGrasp g = coreFinalGrasp(*window_->problem(), X_OH, open, true);
    QVERIFY(g.quality.force_closure);
    QVERIFY(g.quality.epsilon > 0 && g.quality.volume > 0);
    QVERIFY(g.contacts.size() >= 3);
  }

  // A planned force-closure grasp of the built-in Barrett on the glass (bench_physics's): the test
  // runs off the GUI thread, the view plays it back, and the label says held with its figures.
  void testInPhysicsPlaysTheGraspBackAndMarksItHeld() {
    Eigen::Isometry3d X_OH = Eigen::Isometry3d::Identity();
    X_OH.linear() = Eigen::Quaterniond(0.42811078578843115, 0.5030003106727988,
                                       -0.48258281267183945, -0.5751744704595436)
                        .normalized()
                        .toRotationMatrix();
    X_OH.translation() =
        Eigen::Vector3d(30.574823915410523, -6.555298553644163, -37.573894578082474);
    Eigen::VectorXd dofs(4), joints(8);
    dofs << 3.141592653589793, 1.848293993996436, 1.7306801978309507, 1.6920050108634608;
    joints << 3.141592653589793, 1.8144715590092748, 0.6160979973827142, 3.141592653589793,
        1.7249994322537265, 0.5768933987000903, 1.6920050108634608, 0.5640016697238187;
    window_->setHandJoints(X_OH, dofs, joints);
    QVERIFY(window_->handJoints().isApprox(joints, 1e-12));
    PhysicsPlayback& physics = *window_->physicsPlayback();
    QSignalSpy tested(&physics, &PhysicsPlayback::tested);
    QSignalSpy played(&physics, &PhysicsPlayback::playedBack);
    physics.action()->trigger();
    QVERIFY(physics.testing());
    QTRY_COMPARE_WITH_TIMEOUT(tested.count(), 1, 120000);
    QVERIFY(tested.at(0).at(0).toBool());
    QVERIFY(physics.playing());
    // The playback moves the hand (relative to the object, which it pushes).
    QTest::qWait(300);
    const Eigen::Isometry3d during = window_->handPose();
    QTRY_COMPARE_WITH_TIMEOUT(played.count(), 1, 60000);
    QVERIFY(!during.isApprox(X_OH, 1e-12));
    QVERIFY(window_->handPose().isApprox(X_OH, 1e-12));
    QVERIFY(window_->handJoints().isApprox(joints, 1e-12));
    const PhysicsResult& r = physics.lastResult();
    QVERIFY(r.held);
    QCOMPARE(r.directions.size(), std::size_t{6});
    const QString label = QString::fromStdString(window_->scene()->label());
    QVERIFY2(label.contains("held in physics: 6 pushes"), qPrintable(label));

    // Triggered again while it runs, the action cancels the test: nothing is played back.
    physics.action()->trigger();
    QVERIFY(physics.testing());
    physics.action()->trigger();
    QTRY_COMPARE_WITH_TIMEOUT(tested.count(), 2, 60000);
    QVERIFY(!tested.at(1).at(0).toBool());
    QCOMPARE(physics.lastResult().failure, std::string("stopped"));
    QCOMPARE(played.count(), 2);
    QVERIFY(!physics.playing());
    QVERIFY(window_->handPose().isApprox(X_OH, 1e-12));
  }

  // File ▸ Open grasp database: a database holding a final grasp that core computed; the dialog
  // lists the object and its grasps best first, and choosing one shows it with its quality.
  void aGraspChosenFromADatabaseIsShown() {
    Eigen::Isometry3d X_OH = Eigen::Isometry3d::Identity();
    X_OH.linear() = Eigen::AngleAxisd(-M_PI / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();
    X_OH.translation() = Eigen::Vector3d(90, 0, 0);
    const Eigen::VectorXd open = Eigen::VectorXd::Zero(window_->problem()->hand().dofCount());
    const evograsp::FinalGrasp f = coreFinalGrasp(*window_->problem(), X_OH, open, true);
    QVERIFY(f.quality.force_closure);
    store::RunRecord run;
    run.job = "job";
    run.hand = {"h", "Barrett", EVOGRASP_SOURCE_DIR "/resources/hands/barrett/barrett.xml"};
    run.object = {"o", "glass", EVOGRASP_SOURCE_DIR "/resources/objects/glass.xml"};
    for (int rank = 1; rank <= 2; ++rank) {
      store::GraspRecord g;
      g.rank = rank;
      g.X_OH = f.grasp.X_OH;
      g.dofs = f.grasp.dofs;
      g.joints = f.grasp.joint_values;
      g.epsilon = f.quality.epsilon / rank;
      g.volume = f.quality.volume;
      g.force_closure = true;
      for (const GraspContact& c : f.contacts)
        g.contacts.push_back({c.link, c.point_O, c.normal_O, c.mu});
      run.grasps.push_back(g);
    }
    QTemporaryDir dir;
    const QString file = dir.filePath("grasps.sqlite");
    store::GraspDatabase(file.toStdString()).add(run);

    window_->setHandPose(X_OH, open);  // somewhere else first
    QVERIFY(window_->openGraspDatabase(file));
    GraspDatabaseDialog* d = window_->graspDatabaseDialog();
    QVERIFY(d && d->isVisible());
    QCOMPARE(d->objectList()->count(), 1);
    QCOMPARE(d->objectList()->item(0)->text(), QString("glass (2 grasps)"));
    QCOMPARE(d->graspTable()->rowCount(), 2);
    QVERIFY(d->graspTable()->item(0, 0)->text().toDouble() >
            d->graspTable()->item(1, 0)->text().toDouble());
    d->graspTable()->selectRow(0);
    QVERIFY(window_->handPose().isApprox(f.grasp.X_OH, 1e-12));
    QVERIFY(window_->handJoints().isApprox(f.grasp.joint_values, 1e-12));
    QCOMPARE(window_->qualityLabel()->text(), expectedQuality(f));
    QCOMPARE(window_->scene()->contactMarkerCount(), static_cast<int>(f.contacts.size()));

    QString reported;
    window_->setErrorReporter([&reported](const QString&, const QString& m) { reported = m; });
    QVERIFY(!window_->openGraspDatabase(dir.filePath("missing.sqlite")));
    QVERIFY2(reported.contains("no such grasp database"), qPrintable(reported));
    window_->restoreDefaultErrorReporter();
  }

  void executeGraspOfAPlannedPreGraspShowsItsQuality() {
    type("population", "20");
    type("generations", "10");
    type("seed", "3");
    QVERIFY(dialog().fieldsValid());
    QSignalSpy finished(&dialog(), &PlannerDialog::planFinished);
    QTest::mouseClick(child<QPushButton>("startButton"), Qt::LeftButton);
    QTRY_COMPARE_WITH_TIMEOUT(finished.count(), 1, 120000);
    const PlanResult& r = *dialog().result();
    QVERIFY(!r.best.empty());

    auto* execute = child<QPushButton>("executeGraspButton");
    const int rows = std::min<int>(3, dialog().bestTable()->rowCount());
    for (int row = 0; row < rows; ++row) {
      dialog().bestTable()->selectRow(row);
      QVERIFY(execute->isEnabled());
      QTest::mouseClick(execute, Qt::LeftButton);

      const std::vector<double>& state = r.best[static_cast<std::size_t>(row)].state;
      const SearchSpace& space = window_->problem()->space();
      Eigen::VectorXd dofs(window_->problem()->hand().dofCount());
      space.dofValues(state.data(), dofs);
      const evograsp::FinalGrasp f =
          coreFinalGrasp(*window_->problem(), space.handPose(state.data()), dofs, true);
      QCOMPARE(window_->qualityLabel()->text(), expectedQuality(f));
      QCOMPARE(window_->scene()->contactMarkerCount(), static_cast<int>(f.contacts.size()));
      QVERIFY(window_->handPose().isApprox(f.grasp.X_OH, 1e-9));
      // The approach never exceeds 50 mm.
      QVERIFY(
          (window_->handPose().translation() - space.handPose(state.data()).translation()).norm() <=
          50.0 + 1e-6);
    }
  }

  void cleanupTestCase() { window_.reset(); }
};

int main(int argc, char** argv) {
  test::isolateSettings();
  QApplication app(argc, argv);
  FinalGraspGuiTest t;
  return QTest::qExec(&t, argc, argv);
}

#include "FinalGraspGui_test.moc"
