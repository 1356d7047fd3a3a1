#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <QImage>
#include <QMainWindow>
#include <QString>
#include <chrono>
#include <functional>
#include <memory>
#include <vector>

#include "core/evaluation/GraspProblem.h"
#include "core/evaluation/PreGraspEvaluator.h"
#include "core/planners/PlanTypes.h"
#include "core/store/GraspRecord.h"
#include "ui/GraspActions.h"

class QAction;
class QLabel;
class QProgressBar;
class QMenu;
class SoQtExaminerViewer;
class SoSeparator;
class SoSwitch;
class SoPerspectiveCamera;
class SoTransformerDragger;
class SoDragger;

namespace evograsp::render {
class GraspScene;
struct GhostGrasp;
}  // namespace evograsp::render

namespace evograsp::ui {

class EigengraspDialog;
class PlannerDialog;
class LiveFinalGrasps;
class PhysicsPlayback;
class GraspDatabaseDialog;
class ProblemLoader;
struct PlanProgress;

// The evograsp main window: a Coin examiner viewer on a GraspScene, menus for models,
// sessions, views, grasps and the planner. Owns the loaded GraspProblem (shared read-only with
// a running planner) and the hand's current placement.
class MainWindow final : public QMainWindow {
  Q_OBJECT

 public:
  // How errors reach the user; the default shows a QMessageBox named "errorBox".
  using ErrorReporter = std::function<void(const QString& title, const QString& message)>;

  // `grasp_actions` null leaves the final-grasp actions disabled (see GraspActions.h).
  explicit MainWindow(std::unique_ptr<GraspActions> grasp_actions = nullptr,
                      QWidget* parent = nullptr);
  ~MainWindow() override;

  void setErrorReporter(ErrorReporter reporter);
  void restoreDefaultErrorReporter();
  // Asked before a load would stop a running plan; true goes ahead. The default is a Yes/No
  // QMessageBox named "confirmBox" whose default answer is No.
  using Confirmer = std::function<bool(const QString& title, const QString& question)>;
  void setConfirmer(Confirmer confirmer);
  void restoreDefaultConfirmer();

  // A built-in name or a file. On failure the error is reported and the scene stays as it was.
  // During a plan the confirmer is asked first; "no" keeps the plan and loads nothing (false).
  bool openHand(const QString& name_or_path);
  bool openObject(const QString& name_or_path);
  bool openProblem(const QString& hand, const QString& object);
  // The same on a worker thread: returns at once (false when a load is already running) and
  // ends in problemReady() once installed, or problemFailed() after reporting the error. The
  // status bar shows the stage meanwhile.
  bool openProblemInBackground(const QString& hand, const QString& object);
  bool loading() const;
  QString handSpec() const { return hand_spec_; }
  QString objectSpec() const { return object_spec_; }

  bool saveSession(const QString& file);
  bool loadSession(const QString& file);
  // File ▸ Open grasp database: lists its objects and grasps in a dialog (graspDatabaseDialog());
  // a grasp chosen there is shown, its hand and object opened first when they are others.
  bool openGraspDatabase(const QString& file);
  void showStoredGrasp(const store::StoredGrasp& grasp);
  GraspDatabaseDialog* graspDatabaseDialog() const { return database_dialog_; }

  // The 3D view as rendered (from the GL frame buffer; QWidget::grab() would be black).
  QImage grabView();
  bool saveScreenshot(const QString& file);
  void resetCamera();
  // True once the first show() has been followed by the resize that makes Xvfb draw.
  bool viewReady() const { return view_ready_; }

  // Puts the hand in a pre-grasp (thesis chromosome) or at a placement, updating its colour.
  void setHandState(const std::vector<double>& state);
  void setHandPose(const Eigen::Isometry3d& X_OH, const Eigen::VectorXd& dofs);
  // A closed grasp's posture: its joint values, not those its DOFs would give.
  void setHandJoints(const Eigen::Isometry3d& X_OH, const Eigen::VectorXd& dofs,
                     const Eigen::VectorXd& joint_values);
  const Eigen::Isometry3d& handPose() const { return X_OH_; }
  const Eigen::VectorXd& handDofs() const { return dofs_; }
  // The hand's joints as shown: a closed grasp's own, or those its DOFs give.
  const Eigen::VectorXd& handJoints() const { return joints_; }
  // A line under the models' names in the view's label, until the next placement's.
  void showNote(const QString& note) { updateLabel(note); }
  void reportError(const QString& title, const QString& message) { report(title, message); }
  bool handColliding() const { return colliding_; }

  render::GraspScene* scene() const { return scene_.get(); }
  std::shared_ptr<const GraspProblem> problem() const { return problem_; }
  PlannerDialog* plannerDialog() const { return planner_; }
  // Planner ▸ EigenGrasp planner: the dialog beside the window, never over the 3D view.
  void showPlannerBeside();
  EigengraspDialog* eigengraspDialog() const { return eigengrasps_; }
  SoQtExaminerViewer* viewer() const { return viewer_; }
  SoTransformerDragger* dragger() const { return dragger_; }
  QLabel* qualityLabel() const { return quality_; }
  QAction* autoGraspAction() const { return auto_grasp_; }
  QAction* qualityAction() const { return quality_action_; }
  PhysicsPlayback* physicsPlayback() const { return physics_; }

 signals:
  void problemReady();
  void problemFailed(const QString& message);
  // Once, on the event-loop turn after the first show().
  void firstShown();

 protected:
  void closeEvent(QCloseEvent* event) override;
  void showEvent(QShowEvent* event) override;

 private:
  void buildMenus();
  void install(std::shared_ptr<const GraspProblem> problem, const QString& hand_spec,
               const QString& object_spec);
  // install() plus what every successful open does (stop a running plan, remember the files).
  void adopt(std::shared_ptr<const GraspProblem> problem, const QString& hand_spec,
             const QString& object_spec);
  void setLoadingStage(const QString& stage);
  // The menus' way: in the background, the other model kept.
  void openHandInBackground(const QString& spec);
  void openObjectInBackground(const QString& spec);
  void report(const QString& title, const QString& message);
  void chooseHand();
  void chooseObject();
  void chooseSessionToLoad();
  void chooseSessionToSave();
  void chooseGraspDatabase();
  void chooseScreenshot();
  void rememberRecent(const QString& key, const QString& spec);
  void fillRecentMenu();
  void onProgress(const PlanProgress& progress);
  void onPlanFinished(const PlanResult& result);
  void showLiveGrasps(const std::vector<RankedFinalGrasp>& grasps);
  // The translucent hands of `grasps`, labelled with ε and ν, without entry `skip` (-1: none).
  std::vector<render::GhostGrasp> ghostsOf(const std::vector<RankedFinalGrasp>& grasps,
                                           int skip) const;
  bool mayReplaceRun();
  void onDragged();
  void syncDragger();
  void setDraggerActive(bool active);
  void updateLabel(const QString& extra = {});
  // Shared by setHandPose and setHandJoints: `joint_values` null derives them from the DOFs.
  void placeHand(const Eigen::Isometry3d& X_OH, const Eigen::VectorXd& dofs,
                 const Eigen::VectorXd* joint_values);
  void showFinalGrasp(const FinalGrasp& grasp);
  static void draggerMoved(void* self, SoDragger* dragger);

  std::unique_ptr<GraspActions> grasp_actions_;
  ErrorReporter reporter_;
  Confirmer confirmer_;
  std::vector<double> followed_state_;  // the best state the hand shows during a run
  static constexpr int kLiveGraspPeriodMs = 500;
  LiveFinalGrasps* live_grasps_ = nullptr;
  std::chrono::steady_clock::time_point last_live_submit_{};
  std::vector<double> live_state_;  // the best state last sent to live_grasps_

  std::shared_ptr<const GraspProblem> problem_;
  std::unique_ptr<EvaluationScratch> scratch_;  // GUI-thread evaluations (collision colour)
  std::unique_ptr<render::GraspScene> scene_;
  QString hand_spec_, object_spec_;
  Eigen::Isometry3d X_OH_ = Eigen::Isometry3d::Identity();
  Eigen::VectorXd dofs_, joints_;
  bool colliding_ = false;

  SoQtExaminerViewer* viewer_ = nullptr;
  SoSeparator* viewer_root_ = nullptr;  // camera, scene, dragger
  SoPerspectiveCamera* camera_ = nullptr;
  SoSeparator* scene_slot_ = nullptr;
  SoSwitch* dragger_switch_ = nullptr;
  SoTransformerDragger* dragger_ = nullptr;
  bool syncing_dragger_ = false;
  bool view_ready_ = false;
  bool nudged_ = false;

  PlannerDialog* planner_ = nullptr;
  EigengraspDialog* eigengrasps_ = nullptr;
  QMenu* recent_menu_ = nullptr;
  QAction* show_virtual_ = nullptr;
  QAction* show_cones_ = nullptr;
  QAction* show_population_ = nullptr;
  QAction* move_hand_ = nullptr;
  QAction* auto_grasp_ = nullptr;
  QAction* quality_action_ = nullptr;
  PhysicsPlayback* physics_ = nullptr;
  GraspDatabaseDialog* database_dialog_ = nullptr;
  QLabel* quality_ = nullptr;
  QLabel* hand_status_ = nullptr;
  ProblemLoader* loader_ = nullptr;
  QProgressBar* load_progress_ = nullptr;  // busy indicator while loader_ runs
};

}  // namespace evograsp::ui
