#pragma once

#include <QObject>
#include <QTimer>
#include <memory>
#include <vector>

#include "core/evaluation/GraspProblem.h"
#include "core/physics/PhysicsCheck.h"
#include "ui/PhysicsTestRunner.h"

class QAction;

namespace evograsp::ui {

class MainWindow;

// Grasp ▸ Test in physics: tests the hand's current grasp in the physics check off the GUI
// thread (the action again cancels it), then plays the recording back in the view, the hand
// squeezing and the object pushed six ways, seen from the object, and marks the grasp held or
// slipped.
class PhysicsPlayback final : public QObject {
  Q_OBJECT

 public:
  explicit PhysicsPlayback(MainWindow& window);

  QAction* action() const { return action_; }
  bool testing() const { return runner_.running(); }
  bool playing() const { return timer_.isActive(); }
  const PhysicsResult& lastResult() const { return result_; }
  // "held in physics …", "slipped in physics …", as the view's label says it.
  static QString verdict(const PhysicsResult& result, const PhysicsParameters& parameters);

 signals:
  void tested(bool held);  // the result is in; the playback begins
  void playedBack();       // the playback is over, the hand back at the grasp

 private:
  void trigger();
  void onFinished(const PhysicsResult& result, const std::vector<PhysicsFrame>& frames);
  void onFailed(const QString& message);
  void showNextFrame();
  void finish();

  MainWindow& window_;
  PhysicsTestRunner runner_;
  QTimer timer_;
  QAction* action_ = nullptr;
  std::shared_ptr<const GraspProblem> problem_;  // the one tested
  Eigen::Isometry3d X_OH_ = Eigen::Isometry3d::Identity();
  Eigen::VectorXd dofs_, joints_;
  PhysicsResult result_;
  std::vector<PhysicsFrame> frames_;
  std::size_t next_ = 0;
};

}  // namespace evograsp::ui
