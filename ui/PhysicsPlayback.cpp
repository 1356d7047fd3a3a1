#include "ui/PhysicsPlayback.h"

#include <QAction>
#include <QStatusBar>
#include <cmath>

#include "ui/MainWindow.h"

namespace evograsp::ui {

namespace {

// "+x", "−z", or the vector for a direction off the axes.
QString directionName(const Eigen::Vector3d& d) {
  const Eigen::Vector3d u = d.normalized();
  for (int k = 0; k < 3; ++k)
    if (std::abs(std::abs(u[k]) - 1.0) < 1e-9)
      return QString(u[k] > 0 ? "+" : "−") + QChar("xyz"[k]);
  return QString("(%1, %2, %3)").arg(u.x(), 0, 'g', 2).arg(u.y(), 0, 'g', 2).arg(u.z(), 0, 'g', 2);
}

QString phaseName(const PhysicsFrame& f, const PhysicsParameters& p) {
  switch (f.phase) {
    case PhysicsFrame::Phase::Close:
      return QObject::tr("closing");
    case PhysicsFrame::Phase::Squeeze:
      return QObject::tr("squeezing");
    case PhysicsFrame::Phase::Settle:
      return QObject::tr("settling");
    case PhysicsFrame::Phase::Push:
      break;
  }
  return QObject::tr("push %1").arg(
      directionName(p.directions[static_cast<std::size_t>(f.direction)]));
}

}  // namespace

PhysicsPlayback::PhysicsPlayback(MainWindow& window) : QObject(&window), window_(window) {
  action_ = new QAction(tr("Test in &physics"), this);
  action_->setObjectName("physicsTestAction");
  action_->setToolTip(
      tr("Squeeze the current grasp and push the object six ways in MuJoCo; "
         "again to cancel"));
  connect(action_, &QAction::triggered, this, &PhysicsPlayback::trigger);
  connect(&runner_, &PhysicsTestRunner::finished, this, &PhysicsPlayback::onFinished);
  connect(&runner_, &PhysicsTestRunner::failed, this, &PhysicsPlayback::onFailed);
  timer_.setInterval(static_cast<int>(std::lround(1000 * PhysicsHooks{}.frame_seconds)));
  connect(&timer_, &QTimer::timeout, this, &PhysicsPlayback::showNextFrame);
}

void PhysicsPlayback::trigger() {
  if (runner_.running()) {
    runner_.cancel();
    return;
  }
  if (timer_.isActive()) finish();
  problem_ = window_.problem();
  if (!problem_) return;
  X_OH_ = window_.handPose();
  dofs_ = window_.handDofs();
  joints_ = window_.handJoints();
  if (!runner_.start(problem_, X_OH_, dofs_, joints_)) return;
  action_->setText(tr("Cancel &physics test"));
  window_.statusBar()->showMessage(tr("testing the grasp in physics…"));
}

void PhysicsPlayback::onFinished(const PhysicsResult& result,
                                 const std::vector<PhysicsFrame>& frames) {
  action_->setText(tr("Test in &physics"));
  result_ = result;
  emit tested(result.held);
  if (result.failure == "stopped" || window_.problem() != problem_) {
    window_.statusBar()->showMessage(tr("physics test cancelled"), 5000);
    emit playedBack();
    return;
  }
  frames_ = frames;
  next_ = 0;
  timer_.start();
}

void PhysicsPlayback::onFailed(const QString& message) {
  action_->setText(tr("Test in &physics"));
  window_.statusBar()->clearMessage();
  window_.reportError(tr("Physics test failed"), message);
}

void PhysicsPlayback::showNextFrame() {
  if (next_ >= frames_.size() || window_.problem() != problem_) {
    finish();
    return;
  }
  const PhysicsFrame& f = frames_[next_++];
  window_.setHandJoints(f.X_OH, dofs_, f.joint_values);
  window_.statusBar()->showMessage(
      tr("physics: %1, %2 s").arg(phaseName(f, PhysicsParameters{})).arg(f.seconds, 0, 'f', 2));
}

void PhysicsPlayback::finish() {
  timer_.stop();
  frames_.clear();
  if (window_.problem() == problem_) {
    window_.setHandJoints(X_OH_, dofs_, joints_);
    window_.showNote(verdict(result_, PhysicsParameters{}));
  }
  window_.statusBar()->clearMessage();
  emit playedBack();
}

QString PhysicsPlayback::verdict(const PhysicsResult& r, const PhysicsParameters& p) {
  if (!r.held && r.directions.empty())
    return tr("not held in physics: %1").arg(QString::fromStdString(r.failure));
  double worst_mm = 0, worst_deg = 0;
  std::size_t worst = 0;
  for (std::size_t i = 0; i < r.directions.size(); ++i) {
    const PushResult& d = r.directions[i];
    if (!d.held && r.directions[worst].held) worst = i;
    worst_mm = std::max(worst_mm, d.displacement_mm);
    worst_deg = std::max(worst_deg, d.rotation_deg);
  }
  if (r.held)
    return tr("held in physics: %1 pushes moved it at most %2 mm, %3°")
        .arg(r.directions.size())
        .arg(worst_mm, 0, 'g', 3)
        .arg(worst_deg, 0, 'g', 3);
  const PushResult& d = r.directions[worst];
  return tr("slipped in physics: %1 (push %2: %3 mm, %4°)")
      .arg(QString::fromStdString(r.failure), directionName(p.directions[worst]))
      .arg(d.displacement_mm, 0, 'g', 3)
      .arg(d.rotation_deg, 0, 'g', 3);
}

}  // namespace evograsp::ui
