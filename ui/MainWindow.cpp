#include "ui/MainWindow.h"

#include <Inventor/Qt/SoQt.h>
#include <Inventor/Qt/viewers/SoQtExaminerViewer.h>
#include <Inventor/SbViewportRegion.h>
#include <Inventor/actions/SoGLRenderAction.h>
#include <Inventor/draggers/SoTransformerDragger.h>
#include <Inventor/nodes/SoPerspectiveCamera.h>
#include <Inventor/nodes/SoSeparator.h>
#include <Inventor/nodes/SoSwitch.h>

#include <QAction>
#include <QApplication>
#include <QCloseEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QGLWidget>
#include <QLabel>
#include <QListWidget>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QOpenGLWidget>
#include <QProgressBar>
#include <QScreen>
#include <QSettings>
#include <QStatusBar>
#include <QTableWidget>
#include <QTimer>
#include <QToolBar>
#include <QVBoxLayout>
#include <algorithm>
#include <chrono>

#include "core/Errors.h"
#include "core/io/HandLoader.h"
#include "core/io/ObjectLoader.h"
#include "core/io/ResourceLocator.h"
#include "core/planners/AnnealingPlanner.h"
#include "core/store/GraspDatabase.h"
#include "render/CoinInit.h"
#include "render/GraspScene.h"
#include "ui/CoreGraspActions.h"
#include "ui/EigengraspDialog.h"
#include "ui/GraspDatabaseDialog.h"
#include "ui/LiveFinalGrasps.h"
#include "ui/ModelChooser.h"
#include "ui/PhysicsPlayback.h"
#include "ui/PlanProgressText.h"
#include "ui/PlannerDialog.h"
#include "ui/ProblemLoader.h"
#include "ui/Session.h"

namespace evograsp::ui {

namespace {

constexpr int kRecentCount = 8;
const char* kRecentHands = "recent/hands";
const char* kRecentObjects = "recent/objects";

// SoQt keeps its first top-level widget for the life of the process; later windows (tests open
// several) reuse that initialisation.
void initSoQtOnce(QWidget* top_level) {
  static bool initialised = false;
  if (initialised) return;
  render::initCoin();
  SoQt::init(top_level);
  initialised = true;
}

QStringList toQt(const std::vector<std::string>& names) {
  QStringList list;
  for (const auto& n : names) list << QString::fromStdString(n);
  return list;
}

// Built-in names stay names; files become absolute so sessions and recent lists survive a cd.
QString canonicalSpec(const QString& spec) {
  const QFileInfo info(spec);
  return info.exists() && info.isFile() ? info.absoluteFilePath() : spec;
}

class WaitCursor {
 public:
  WaitCursor() { QApplication::setOverrideCursor(Qt::WaitCursor); }
  ~WaitCursor() { QApplication::restoreOverrideCursor(); }
  WaitCursor(const WaitCursor&) = delete;
  WaitCursor& operator=(const WaitCursor&) = delete;
};

Eigen::Isometry3d draggerPose(const SoTransformerDragger& d) {
  const SbVec3f t = d.translation.getValue();
  float x, y, z, w;
  d.rotation.getValue().getValue(x, y, z, w);
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::Quaterniond(w, x, y, z).normalized().toRotationMatrix();
  X.translation() = Eigen::Vector3d(t[0], t[1], t[2]);
  return X;
}

}  // namespace

MainWindow::MainWindow(std::unique_ptr<GraspActions> grasp_actions, QWidget* parent)
    : QMainWindow(parent), grasp_actions_(std::move(grasp_actions)) {
  setObjectName("mainWindow");
  setWindowTitle(tr("EvoGrasp"));
  initSoQtOnce(this);
  restoreDefaultErrorReporter();
  restoreDefaultConfirmer();

  auto* central = new QWidget(this);
  auto* layout = new QVBoxLayout(central);
  layout->setContentsMargins(0, 0, 0, 0);
  viewer_ = new SoQtExaminerViewer(central);
  layout->addWidget(viewer_->getWidget());
  setCentralWidget(central);

  // Our own camera comes first in the graph: the scene's label overlay brings an orthographic
  // camera that the viewer would otherwise adopt as its own.
  viewer_root_ = new SoSeparator;
  viewer_root_->ref();
  camera_ = new SoPerspectiveCamera;
  viewer_root_->addChild(camera_);
  scene_slot_ = new SoSeparator;
  viewer_root_->addChild(scene_slot_);
  dragger_switch_ = new SoSwitch;
  dragger_switch_->whichChild = SO_SWITCH_NONE;
  dragger_ = new SoTransformerDragger;
  dragger_->addValueChangedCallback(&MainWindow::draggerMoved, this);
  dragger_switch_->addChild(dragger_);
  viewer_root_->addChild(dragger_switch_);
  viewer_->setSceneGraph(viewer_root_);
  viewer_->setBackgroundColor(SbColor(0.18f, 0.2f, 0.24f));
  // Translucent objects and ghost hands drawn back to front after the opaque ones, triangle by
  // triangle: fingers inside a glass stay visible, and the glass's inner faces no longer show
  // as radial lines across it.
  viewer_->setTransparencyType(SoGLRenderAction::SORTED_OBJECT_SORTED_TRIANGLE_BLEND);

  live_grasps_ = new LiveFinalGrasps(this);
  connect(live_grasps_, &LiveFinalGrasps::ready, this, &MainWindow::showLiveGrasps);
  planner_ = new PlannerDialog(this);
  eigengrasps_ = new EigengraspDialog(this);
  connect(planner_, &PlannerDialog::progressed, this, &MainWindow::onProgress);
  connect(planner_, &PlannerDialog::stateSelected, this, &MainWindow::setHandState);
  connect(planner_, &PlannerDialog::resultsCleared, this, [this] {
    if (scene_) scene_->clearPopulation();
    updateLabel();
  });
  connect(planner_, &PlannerDialog::planFinished, this, &MainWindow::onPlanFinished);
  connect(planner_, &PlannerDialog::planStarted, this, [this] {
    live_grasps_->cancel();
    if (scene_) scene_->clearFinalGrasps();
    last_live_submit_ = {};
    live_state_.clear();
  });
  connect(planner_, &PlannerDialog::planFailed, this,
          [this](const QString& message) { report(tr("Planning failed"), message); });
  connect(planner_, &PlannerDialog::executeGraspRequested, this,
          [this](const std::vector<double>& state) {
            if (!grasp_actions_ || !problem_) return;
            try {
              showFinalGrasp(grasp_actions_->executeGrasp(*problem_, state));
            } catch (const std::exception& e) {
              report(tr("Execute grasp failed"), QString::fromStdString(e.what()));
            }
          });
  planner_->setFinalGraspAvailable(grasp_actions_ != nullptr);
  connect(eigengrasps_, &EigengraspDialog::amplitudesChanged, this,
          [this](const Eigen::VectorXd& a) {
            if (!problem_) return;
            Eigen::VectorXd dofs(problem_->hand().dofCount());
            problem_->hand().eigengrasps.amplitudesToDofsUnclamped(a, dofs);
            problem_->hand().clampDofs(dofs);
            setHandPose(X_OH_, dofs);
          });

  hand_status_ = new QLabel;
  hand_status_->setObjectName("handStatusLabel");
  quality_ = new QLabel(tr("ε = —   ν = —"));
  quality_->setObjectName("qualityLabel");
  quality_->setEnabled(grasp_actions_ != nullptr);
  quality_->setToolTip(grasp_actions_ ? tr("Quality of the last final grasp")
                                      : tr(kNeedsFinalGrasp));
  statusBar()->addWidget(hand_status_, 1);
  statusBar()->addPermanentWidget(quality_);
  load_progress_ = new QProgressBar;
  load_progress_->setObjectName("loadProgress");
  load_progress_->setRange(0, 0);  // busy: the stages have no known length
  load_progress_->setMaximumWidth(160);
  load_progress_->setVisible(false);
  statusBar()->addPermanentWidget(load_progress_);
  loader_ = new ProblemLoader(this);
  connect(loader_, &ProblemLoader::progress, this, &MainWindow::setLoadingStage);
  connect(loader_, &ProblemLoader::loaded, this,
          [this](std::shared_ptr<const GraspProblem> problem, const QString& hand,
                 const QString& object) {
            setLoadingStage({});
            adopt(std::move(problem), hand, object);
            emit problemReady();
          });
  connect(loader_, &ProblemLoader::failed, this, [this](const QString& message) {
    setLoadingStage({});
    report(tr("Cannot open the model"), message);
    emit problemFailed(message);
  });

  buildMenus();
  resize(1100, 800);
}

MainWindow::~MainWindow() {
  // The planner thread may still hold the problem; end it before anything else goes.
  planner_->runner().blockSignals(true);
  planner_->runner().stopAndWait();
  viewer_->setSceneGraph(nullptr);
  delete viewer_;
  scene_slot_->removeAllChildren();
  scene_.reset();
  viewer_root_->unref();
}

void MainWindow::buildMenus() {
  QMenu* file = menuBar()->addMenu(tr("&File"));
  QAction* open_hand = file->addAction(tr("Open &hand…"), this, &MainWindow::chooseHand);
  open_hand->setObjectName("openHandAction");
  QAction* open_object = file->addAction(tr("Open &object…"), this, &MainWindow::chooseObject);
  open_object->setObjectName("openObjectAction");
  recent_menu_ = file->addMenu(tr("Open &recent"));
  connect(recent_menu_, &QMenu::aboutToShow, this, &MainWindow::fillRecentMenu);
  file->addSeparator();
  file->addAction(tr("&Load session…"), this, &MainWindow::chooseSessionToLoad)
      ->setObjectName("loadSessionAction");
  file->addAction(tr("&Save session…"), this, &MainWindow::chooseSessionToSave)
      ->setObjectName("saveSessionAction");
  file->addAction(tr("Open grasp &database…"), this, &MainWindow::chooseGraspDatabase)
      ->setObjectName("openGraspDatabaseAction");
  file->addSeparator();
  QAction* screenshot =
      file->addAction(tr("Export &screenshot (PNG)…"), this, &MainWindow::chooseScreenshot);
  screenshot->setObjectName("screenshotAction");
  file->addSeparator();
  file->addAction(tr("&Quit"), this, &QWidget::close, QKeySequence::Quit);

  QMenu* view = menuBar()->addMenu(tr("&View"));
  QAction* reset = view->addAction(tr("&Reset camera"), this, &MainWindow::resetCamera);
  reset->setObjectName("resetCameraAction");
  const auto toggle = [&](const QString& text, const char* name, auto apply) {
    QAction* a = view->addAction(text);
    a->setObjectName(name);
    a->setCheckable(true);
    a->setChecked(true);
    connect(a, &QAction::toggled, this, [this, apply](bool on) {
      if (scene_) apply(*scene_, on);
    });
    return a;
  };
  show_virtual_ = toggle(tr("Show &virtual contacts"), "showVirtualContactsAction",
                         [](render::GraspScene& s, bool on) { s.setVirtualContactsVisible(on); });
  show_cones_ = toggle(tr("Show &friction cones"), "showFrictionConesAction",
                       [](render::GraspScene& s, bool on) { s.setFrictionConesVisible(on); });
  show_population_ = toggle(tr("Show &population"), "showPopulationAction",
                            [](render::GraspScene& s, bool on) { s.setPopulationVisible(on); });

  QMenu* grasp = menuBar()->addMenu(tr("&Grasp"));
  grasp->setToolTipsVisible(true);  // the disabled actions say why
  QAction* eigen = grasp->addAction(tr("&Eigengrasps…"), this, [this] {
    eigengrasps_->show();
    eigengrasps_->raise();
  });
  eigen->setObjectName("eigengraspAction");
  move_hand_ = grasp->addAction(tr("&Move hand with dragger"));
  move_hand_->setObjectName("moveHandAction");
  move_hand_->setCheckable(true);
  move_hand_->setToolTip(tr("Drag the hand; Esc toggles between camera and dragger"));
  connect(move_hand_, &QAction::toggled, this, &MainWindow::setDraggerActive);
  grasp->addSeparator();
  auto_grasp_ = grasp->addAction(tr("&Auto grasp"), this, [this] {
    if (!grasp_actions_ || !problem_) return;
    try {
      showFinalGrasp(grasp_actions_->autoGrasp(*problem_, X_OH_, dofs_));
    } catch (const std::exception& e) {
      report(tr("Auto grasp failed"), QString::fromStdString(e.what()));
    }
  });
  auto_grasp_->setObjectName("autoGraspAction");
  quality_action_ = grasp->addAction(tr("Live ε/ν &readout"));
  quality_action_->setObjectName("qualityAction");
  quality_action_->setCheckable(true);
  connect(quality_action_, &QAction::toggled, quality_, &QWidget::setVisible);
  quality_action_->setChecked(true);
  physics_ = new PhysicsPlayback(*this);
  grasp->addAction(physics_->action());
  for (QAction* a : {auto_grasp_, quality_action_}) {
    a->setEnabled(grasp_actions_ != nullptr);
    if (!grasp_actions_) a->setToolTip(tr(kNeedsFinalGrasp));
  }

  QMenu* plan = menuBar()->addMenu(tr("&Planner"));
  QAction* planner =
      plan->addAction(tr("&EigenGrasp planner…"), this, &MainWindow::showPlannerBeside);
  planner->setObjectName("plannerAction");

  QToolBar* tools = addToolBar(tr("Main"));
  tools->setObjectName("mainToolBar");
  for (QAction* a : {open_hand, open_object, planner, eigen, reset, screenshot})
    tools->addAction(a);
  tools->addAction(move_hand_);
}

void MainWindow::showPlannerBeside() {
  planner_->show();
  planner_->raise();
  const QScreen* screen = this->screen();
  if (!screen) return;
  const QRect room = screen->availableGeometry();
  const QRect window = frameGeometry();
  const QSize panel = planner_->frameGeometry().size().boundedTo(room.size());
  // Right of the window, else left of it; when neither side has room, the window gives way.
  int x = window.right() + 1;
  if (x + panel.width() > room.right() + 1) x = window.left() - panel.width();
  if (x < room.left()) {
    const int width = std::max(480, room.width() - panel.width());
    resize(width - (window.width() - this->width()), height());
    move(room.left(), window.top());
    x = room.left() + frameGeometry().width();
  }
  planner_->move(x, std::max(room.top(), window.top()));
}

void MainWindow::setErrorReporter(ErrorReporter reporter) {
  reporter_ = std::move(reporter);
}

void MainWindow::restoreDefaultConfirmer() {
  confirmer_ = [this](const QString& title, const QString& question) {
    QMessageBox box(QMessageBox::Question, title, question, QMessageBox::Yes | QMessageBox::No,
                    this);
    box.setObjectName("confirmBox");
    box.setDefaultButton(QMessageBox::No);
    return box.exec() == QMessageBox::Yes;
  };
}

void MainWindow::restoreDefaultErrorReporter() {
  reporter_ = [this](const QString& title, const QString& message) {
    QMessageBox box(QMessageBox::Warning, title, message, QMessageBox::Ok, this);
    box.setObjectName("errorBox");
    box.exec();
  };
}

void MainWindow::report(const QString& title, const QString& message) {
  statusBar()->showMessage(message, 10000);
  if (reporter_) reporter_(title, message);
}

bool MainWindow::openHand(const QString& spec) {
  return openProblem(spec, object_spec_.isEmpty() ? QStringLiteral("glass") : object_spec_);
}

bool MainWindow::openObject(const QString& spec) {
  return openProblem(hand_spec_.isEmpty() ? QStringLiteral("barrett") : hand_spec_, spec);
}

void MainWindow::openHandInBackground(const QString& spec) {
  if (!openProblemInBackground(spec,
                               object_spec_.isEmpty() ? QStringLiteral("glass") : object_spec_))
    statusBar()->showMessage(tr("Still loading; try again when it is done"), 5000);
}

void MainWindow::openObjectInBackground(const QString& spec) {
  if (!openProblemInBackground(hand_spec_.isEmpty() ? QStringLiteral("barrett") : hand_spec_, spec))
    statusBar()->showMessage(tr("Still loading; try again when it is done"), 5000);
}

bool MainWindow::mayReplaceRun() {
  if (!planner_->running()) return true;
  return confirmer_(tr("A plan is running"),
                    tr("Loading another model stops the running plan and clears its results "
                       "(File ▸ Save session keeps them). Load anyway?"));
}

void MainWindow::setConfirmer(Confirmer confirmer) {
  confirmer_ = std::move(confirmer);
}

bool MainWindow::openProblem(const QString& hand_spec, const QString& object_spec) {
  if (!mayReplaceRun()) return false;
  const ProblemRequest request{canonicalSpec(hand_spec), canonicalSpec(object_spec), problem_,
                               hand_spec_, object_spec_};
  std::shared_ptr<const GraspProblem> problem;
  try {
    const WaitCursor wait;
    problem = loadProblem(request);
  } catch (const std::exception& e) {
    report(tr("Cannot open the model"), QString::fromStdString(e.what()));
    return false;
  }
  adopt(std::move(problem), request.hand_spec, request.object_spec);
  return true;
}

bool MainWindow::openProblemInBackground(const QString& hand_spec, const QString& object_spec) {
  if (!mayReplaceRun()) return false;
  if (!loader_->start({canonicalSpec(hand_spec), canonicalSpec(object_spec), problem_, hand_spec_,
                       object_spec_}))
    return false;
  setLoadingStage(tr("Loading %1 and %2…").arg(hand_spec, object_spec));
  return true;
}

bool MainWindow::loading() const {
  return loader_->busy();
}

void MainWindow::setLoadingStage(const QString& stage) {
  load_progress_->setVisible(!stage.isEmpty());
  if (stage.isEmpty())
    statusBar()->clearMessage();
  else
    statusBar()->showMessage(stage);
}

void MainWindow::adopt(std::shared_ptr<const GraspProblem> problem, const QString& hand_id,
                       const QString& object_id) {
  // A plan of the old problem would fill the table with states of another hand.
  planner_->runner().stopAndWait();
  live_grasps_->cancel();
  install(std::move(problem), hand_id, object_id);
  if (QFileInfo(hand_id).isFile()) rememberRecent(kRecentHands, hand_id);
  if (QFileInfo(object_id).isFile()) rememberRecent(kRecentObjects, object_id);
}

void MainWindow::install(std::shared_ptr<const GraspProblem> problem, const QString& hand_spec,
                         const QString& object_spec) {
  auto scene = std::make_unique<render::GraspScene>(problem->hand(), problem->object());
  scene_slot_->removeAllChildren();
  scene_ = std::move(scene);
  scene_slot_->addChild(scene_->root());
  scene_->setLabelColour({0.92f, 0.93f, 0.96f});  // on the viewer's dark background
  scene_->setVirtualContactsVisible(show_virtual_->isChecked());
  scene_->setFrictionConesVisible(show_cones_->isChecked());
  scene_->setPopulationVisible(show_population_->isChecked());

  problem_ = std::move(problem);
  scratch_ = std::make_unique<EvaluationScratch>(*problem_);
  hand_spec_ = hand_spec;
  object_spec_ = object_spec;
  for (const auto* warnings : {&problem_->hand().warnings, &problem_->object().warnings})
    for (const auto& w : *warnings)
      statusBar()->showMessage(tr("warning: %1").arg(QString::fromStdString(w)), 10000);

  const double size = std::max(20.0, 0.6 * problem_->object().max_radius);
  dragger_->scaleFactor.setValue(static_cast<float>(size), static_cast<float>(size),
                                 static_cast<float>(size));
  eigengrasps_->setBasis(problem_->hand().eigengrasps);
  planner_->setProblem(problem_);
  setWindowTitle(tr("EvoGrasp — %1 + %2")
                     .arg(QString::fromStdString(problem_->hand().name))
                     .arg(QString::fromStdString(problem_->object().name)));
  // GraspIt!'s planner-dialog start: amplitudes at their minimum, the hand above the object.
  setHandState(AnnealingPlanner::initialState(problem_->space()));
  updateLabel();
  resetCamera();
}

void MainWindow::setHandState(const std::vector<double>& state) {
  if (!problem_ || static_cast<int>(state.size()) != problem_->space().size()) return;
  Eigen::VectorXd dofs(problem_->hand().dofCount());
  problem_->space().dofValues(state.data(), dofs);
  setHandPose(problem_->space().handPose(state.data()), dofs);
}

void MainWindow::setHandPose(const Eigen::Isometry3d& X_OH, const Eigen::VectorXd& dofs) {
  placeHand(X_OH, dofs, nullptr);
}

void MainWindow::setHandJoints(const Eigen::Isometry3d& X_OH, const Eigen::VectorXd& dofs,
                               const Eigen::VectorXd& joint_values) {
  placeHand(X_OH, dofs, &joint_values);
}

void MainWindow::placeHand(const Eigen::Isometry3d& X_OH, const Eigen::VectorXd& dofs,
                           const Eigen::VectorXd* joint_values) {
  if (!problem_ || dofs.size() != problem_->hand().dofCount()) return;
  if (joint_values &&
      joint_values->size() != static_cast<Eigen::Index>(problem_->hand().joints.size()))
    return;
  X_OH_ = X_OH;
  dofs_ = dofs;
  // ε and ν belong to one final grasp: any other placement clears them.
  scene_->clearContacts();
  quality_->setText(tr("ε = —   ν = —"));
  const Evaluation e = joint_values
                           ? evaluateJoints(*problem_, X_OH_, dofs_, *joint_values, *scratch_)
                           : evaluatePose(*problem_, X_OH_, dofs_, *scratch_);
  const auto& X_HL = scratch_->hand.X_HL;  // filled by the evaluation's forward kinematics
  joints_ = scratch_->hand.joint_values;
  scene_->setHand(X_OH_, X_HL);
  scene_->setVirtualContactsFromHand(X_OH_, X_HL);
  colliding_ = !e.legal;
  scene_->setHandColliding(colliding_);
  if (e.legal) {
    hand_status_->setText(tr("legal, Q_pre = %1").arg(e.energy, 0, 'g', 6));
  } else {
    // The report walks every pair; only worth it for the status line of an illegal pose.
    const CollisionReport r = problem_->collision().report(X_OH_, X_HL, scratch_->collision);
    QStringList links;
    for (int l = 0; l < problem_->hand().linkCount(); ++l)
      if ((r.with_object | r.with_hand) & (std::uint64_t{1} << l))
        links << QString::fromStdString(problem_->hand().links[static_cast<std::size_t>(l)].name);
    hand_status_->setText(tr("colliding: %1").arg(links.join(", ")));
  }
  eigengrasps_->setAmplitudes(problem_->hand().eigengrasps.dofsToAmplitudes(dofs_));
  syncDragger();
}

void MainWindow::syncDragger() {
  if (syncing_dragger_) return;
  syncing_dragger_ = true;
  const Eigen::Vector3d t = X_OH_.translation();
  const Eigen::Quaterniond q(X_OH_.linear());
  dragger_->translation.setValue(static_cast<float>(t.x()), static_cast<float>(t.y()),
                                 static_cast<float>(t.z()));
  dragger_->rotation.setValue(static_cast<float>(q.x()), static_cast<float>(q.y()),
                              static_cast<float>(q.z()), static_cast<float>(q.w()));
  syncing_dragger_ = false;
}

void MainWindow::draggerMoved(void* self, SoDragger* /*dragger*/) {
  static_cast<MainWindow*>(self)->onDragged();
}

void MainWindow::onDragged() {
  if (syncing_dragger_ || !problem_) return;
  syncing_dragger_ = true;  // the dragger already shows this pose
  setHandPose(draggerPose(*dragger_), dofs_);
  syncing_dragger_ = false;
}

void MainWindow::setDraggerActive(bool active) {
  dragger_switch_->whichChild = active ? SO_SWITCH_ALL : SO_SWITCH_NONE;
  viewer_->setViewing(!active);  // draggers only get events outside viewing mode
  if (move_hand_->isChecked() != active) move_hand_->setChecked(active);
}

void MainWindow::onProgress(const PlanProgress& p) {
  if (!scene_ || !problem_) return;
  scene_->setPopulation(problem_->space(), p.snapshot);
  // The solid hand follows the search: it shows the best pre-grasp so far.
  if (!p.snapshot.best.empty() && p.snapshot.best.front().state != followed_state_) {
    followed_state_ = p.snapshot.best.front().state;
    setHandState(followed_state_);
  }
  // Closed into final grasps off this thread, at most about twice a second; a best list the
  // throttle held back goes at the next report, so the last one is never missed.
  const auto now = std::chrono::steady_clock::now();
  if (!p.snapshot.best.empty() && p.snapshot.best.front().state != live_state_ &&
      now - last_live_submit_ >= std::chrono::milliseconds(kLiveGraspPeriodMs)) {
    last_live_submit_ = now;
    live_state_ = p.snapshot.best.front().state;
    live_grasps_->submit(problem_, p.snapshot.best);
  }
  updateLabel(tr("%1, %2 evaluations, best %3")
                  .arg(planner_->readout(p.snapshot).counter)
                  .arg(groupedNumber(p.snapshot.evaluations))
                  .arg(p.snapshot.best_energy, 0, 'g', 6));
}

void MainWindow::showLiveGrasps(const std::vector<RankedFinalGrasp>& grasps) {
  if (!scene_ || !planner_->running()) return;
  scene_->setFinalGrasps(ghostsOf(grasps, -1));
}

std::vector<render::GhostGrasp> MainWindow::ghostsOf(const std::vector<RankedFinalGrasp>& grasps,
                                                     int skip) const {
  std::vector<render::GhostGrasp> ghosts;
  for (std::size_t i = 0; i < grasps.size(); ++i) {
    if (static_cast<int>(i) == skip) continue;
    const evograsp::FinalGrasp& f = grasps[i].grasp;
    render::GhostGrasp g;
    g.X_OH = f.grasp.X_OH;
    g.X_HL = f.grasp.X_HL;
    g.force_closure = f.quality.force_closure;
    g.label = g.force_closure ? tr("ε %1  ν %2")
                                    .arg(f.quality.epsilon, 0, 'f', 3)
                                    .arg(f.quality.volume, 0, 'f', 3)
                                    .toStdString()
                              : tr("no force closure").toStdString();
    ghosts.push_back(std::move(g));
  }
  return ghosts;
}

void MainWindow::onPlanFinished(const PlanResult& r) {
  followed_state_.clear();
  live_grasps_->cancel();
  // As GraspIt! does after a plan, show the best pre-grasp; then, when the plan closed one into
  // force closure, the best such final grasp, closed, with its contacts.
  if (!r.best.empty()) planner_->bestTable()->selectRow(0);
  const auto closure =
      std::find_if(r.final_grasps.begin(), r.final_grasps.end(),
                   [](const RankedFinalGrasp& g) { return g.grasp.quality.force_closure; });
  if (closure != r.final_grasps.end()) {
    showFinalGrasp(shownGrasp(closure->grasp));
  }
  // The plan's own final grasps replace the live ones; the one in the solid hand is not repeated.
  scene_->setFinalGrasps(ghostsOf(
      r.final_grasps,
      closure == r.final_grasps.end() ? -1 : static_cast<int>(closure - r.final_grasps.begin())));
  // The population has gathered at the object: frame what it found.
  resetCamera();
  const QString done = planner_->finishText(r);
  updateLabel(closure == r.final_grasps.end()
                  ? tr("%1; no final grasp in force closure").arg(done)
                  : tr("%1\nbest final grasp: %2").arg(done, quality_->text()));
}

void MainWindow::updateLabel(const QString& extra) {
  if (!scene_ || !problem_) return;
  QString text = QString::fromStdString(problem_->hand().name + " + " + problem_->object().name);
  if (!extra.isEmpty()) text += "\n" + extra;
  scene_->setLabel(text.toStdString());
}

void MainWindow::showFinalGrasp(const FinalGrasp& g) {
  if (g.joint_values.size() > 0)
    setHandJoints(g.X_OH, g.dofs, g.joint_values);
  else
    setHandPose(g.X_OH, g.dofs);
  scene_->setContacts(g.contacts);
  const QString quality =
      g.force_closure ? tr("ε = %1   ν = %2").arg(g.epsilon, 0, 'g', 4).arg(g.volume, 0, 'g', 4)
                      : tr("no force closure");
  quality_->setText(quality);
  // In the view as well, as thesis Fig. 4.15 labels its final grasps.
  updateLabel(tr("%1 contacts, %2").arg(g.contacts.size()).arg(quality));
}

void MainWindow::resetCamera() {
  if (!scene_) return;
  // Objects stand on z (GraspIt!'s convention): look at them from the side, a little above.
  camera_->orientation.setValue(SbVec3f(1, 0, 0), 1.22f);
  camera_->viewAll(scene_->framing(), viewer_->getViewportRegion());
  // viewAll fits the bounding sphere, which is loose around a box (the object fills under half
  // of the view): come closer, so that the box itself fills most of it. The examiner viewer
  // sets the clipping planes anew for every frame.
  constexpr float kCloser = 0.6f;
  SbVec3f forward;
  camera_->orientation.getValue().multVec(SbVec3f(0, 0, -1), forward);
  const float distance = camera_->focalDistance.getValue();
  camera_->position = camera_->position.getValue() + forward * (distance * (1 - kCloser));
  camera_->focalDistance = distance * kCloser;
  viewer_->saveHomePosition();
}

QImage MainWindow::grabView() {
  QWidget* gl = viewer_->getGLWidget();
  if (auto* legacy = qobject_cast<QGLWidget*>(gl)) {
    viewer_->render();
    return legacy->grabFrameBuffer();
  }
  if (auto* modern = qobject_cast<QOpenGLWidget*>(gl)) return modern->grabFramebuffer();
  return {};
}

bool MainWindow::saveScreenshot(const QString& file) {
  const QImage image = grabView();
  if (image.isNull()) {
    report(tr("Screenshot failed"), tr("The 3D view could not be read back"));
    return false;
  }
  if (!image.save(file, "PNG")) {
    report(tr("Screenshot failed"), tr("%1: cannot write the PNG").arg(file));
    return false;
  }
  statusBar()->showMessage(tr("saved %1").arg(file), 5000);
  return true;
}

bool MainWindow::saveSession(const QString& file) {
  if (!problem_) {
    report(tr("Cannot save the session"), tr("Load a hand and an object first"));
    return false;
  }
  try {
    Session s;
    s.hand = hand_spec_.toStdString();
    s.object = object_spec_.toStdString();
    s.settings = planner_->settings();
    s.result = planner_->result();
    writeSession(file.toStdString(), s, problem_->space());
  } catch (const std::exception& e) {
    report(tr("Cannot save the session"), QString::fromStdString(e.what()));
    return false;
  }
  statusBar()->showMessage(tr("saved %1").arg(file), 5000);
  return true;
}

bool MainWindow::loadSession(const QString& file) {
  Session s;
  try {
    s = readSession(file.toStdString());
  } catch (const std::exception& e) {
    report(tr("Cannot load the session"), QString::fromStdString(e.what()));
    return false;
  }
  const QString hand = QString::fromStdString(s.hand), object = QString::fromStdString(s.object);
  if ((hand != hand_spec_ || object != object_spec_ || !problem_) && !openProblem(hand, object))
    return false;
  if (planner_->running()) planner_->runner().stopAndWait();
  planner_->setSettings(s.settings);
  if (s.result) {
    for (const ScoredState& b : s.result->best)
      if (static_cast<int>(b.state.size()) != problem_->space().size()) {
        report(tr("Cannot load the session"),
               tr("%1: a best state has %2 values; %3 has %4 search variables")
                   .arg(file)
                   .arg(b.state.size())
                   .arg(QString::fromStdString(problem_->hand().name))
                   .arg(problem_->space().size()));
        return false;
      }
    planner_->setResult(*s.result);
    if (!s.result->best.empty()) planner_->bestTable()->selectRow(0);
  }
  return true;
}

void MainWindow::chooseHand() {
  ModelChooser chooser(ModelChooser::Kind::Hand,
                       toQt(io::ResourceLocator::fromEnvironment().handNames()), this);
  if (chooser.exec() == QDialog::Accepted) openHandInBackground(chooser.choice());
}

void MainWindow::chooseObject() {
  ModelChooser chooser(ModelChooser::Kind::Object,
                       toQt(io::ResourceLocator::fromEnvironment().objectNames()), this);
  if (chooser.exec() == QDialog::Accepted) openObjectInBackground(chooser.choice());
}

void MainWindow::chooseSessionToLoad() {
  const QString file = QFileDialog::getOpenFileName(this, tr("Load session"), QString(),
                                                    tr("EvoGrasp session (*.json)"));
  if (!file.isEmpty()) loadSession(file);
}

void MainWindow::chooseGraspDatabase() {
  const QString file =
      QFileDialog::getOpenFileName(this, tr("Open grasp database"), QString(),
                                   tr("Grasp database (*.sqlite *.db);;All files (*)"));
  if (!file.isEmpty()) openGraspDatabase(file);
}

bool MainWindow::openGraspDatabase(const QString& file) {
  std::vector<store::StoredGrasp> grasps;
  try {
    const WaitCursor wait;
    grasps =
        store::GraspDatabase(file.toStdString(), store::GraspDatabase::Access::ReadOnly).grasps();
  } catch (const std::exception& e) {
    report(tr("Cannot open the grasp database"), QString::fromStdString(e.what()));
    return false;
  }
  delete database_dialog_;
  database_dialog_ = new GraspDatabaseDialog(file, std::move(grasps), this);
  connect(database_dialog_, &GraspDatabaseDialog::graspChosen, this, &MainWindow::showStoredGrasp);
  database_dialog_->show();
  if (database_dialog_->objectList()->count() > 0) database_dialog_->objectList()->setCurrentRow(0);
  return true;
}

void MainWindow::showStoredGrasp(const store::StoredGrasp& stored) {
  const QString hand = QString::fromStdString(stored.hand.path);
  const QString object = QString::fromStdString(stored.object.path);
  if ((!problem_ || canonicalSpec(hand) != hand_spec_ || canonicalSpec(object) != object_spec_) &&
      !openProblem(hand, object))
    return;
  const store::GraspRecord& g = stored.grasp;
  FinalGrasp f;
  f.X_OH = g.X_OH;
  f.dofs = g.dofs;
  f.joint_values = g.joints;
  f.force_closure = g.force_closure;
  f.epsilon = g.epsilon;
  f.volume = g.volume;
  for (const store::ContactRecord& c : g.contacts) {
    GraspContact contact;
    contact.point_O = c.point_O;
    contact.normal_O = c.normal_O;
    contact.mu = c.mu;
    contact.link = c.link;
    f.contacts.push_back(contact);
  }
  showFinalGrasp(f);
}

void MainWindow::chooseSessionToSave() {
  QString file = QFileDialog::getSaveFileName(this, tr("Save session"), "session.json",
                                              tr("EvoGrasp session (*.json)"));
  if (file.isEmpty()) return;
  if (QFileInfo(file).suffix().isEmpty()) file += ".json";
  saveSession(file);
}

void MainWindow::chooseScreenshot() {
  QString file = QFileDialog::getSaveFileName(this, tr("Export screenshot"), "evograsp.png",
                                              tr("PNG image (*.png)"));
  if (file.isEmpty()) return;
  if (QFileInfo(file).suffix().isEmpty()) file += ".png";
  saveScreenshot(file);
}

void MainWindow::rememberRecent(const QString& key, const QString& spec) {
  QSettings settings;
  QStringList list = settings.value(key).toStringList();
  list.removeAll(spec);
  list.prepend(spec);
  while (list.size() > kRecentCount) list.removeLast();
  settings.setValue(key, list);
}

void MainWindow::fillRecentMenu() {
  recent_menu_->clear();
  QSettings settings;
  const QStringList hands = settings.value(kRecentHands).toStringList();
  const QStringList objects = settings.value(kRecentObjects).toStringList();
  for (const QString& h : hands)
    recent_menu_->addAction(tr("Hand: %1").arg(h), this, [this, h] { openHandInBackground(h); });
  if (!hands.isEmpty() && !objects.isEmpty()) recent_menu_->addSeparator();
  for (const QString& o : objects)
    recent_menu_->addAction(tr("Object: %1").arg(o), this,
                            [this, o] { openObjectInBackground(o); });
  if (hands.isEmpty() && objects.isEmpty())
    recent_menu_->addAction(tr("(none)"))->setEnabled(false);
}

void MainWindow::closeEvent(QCloseEvent* event) {
  // Closing ends the planner thread cleanly; whatever it found is kept in the table.
  planner_->runner().stopAndWait();
  planner_->close();
  eigengrasps_->close();
  event->accept();
}

void MainWindow::showEvent(QShowEvent* event) {
  QMainWindow::showEvent(event);
  if (nudged_) return;
  nudged_ = true;
  QTimer::singleShot(0, this, [this] { emit firstShown(); });
  // Under Xvfb without a window manager the GL area stays black until the window is resized
  // once after it is shown; a pixel and back is enough and invisible elsewhere.
  QTimer::singleShot(50, this, [this] {
    resize(width() + 1, height());
    QTimer::singleShot(50, this, [this] {
      resize(width() - 1, height());
      QTimer::singleShot(50, this, [this] { view_ready_ = true; });
    });
  });
}

}  // namespace evograsp::ui
