#pragma once

#include <QObject>
#include <QString>
#include <memory>
#include <thread>
#include <vector>

#include "core/evaluation/GraspProblem.h"
#include "core/physics/PhysicsCheck.h"

namespace evograsp::ui {

// Grasp ▸ Test in physics: one grasp in core's physics check, recorded for playing back, on a
// thread of its own, never the GUI thread. Results come back on the GUI thread.
class PhysicsTestRunner final : public QObject {
  Q_OBJECT

 public:
  explicit PhysicsTestRunner(QObject* parent = nullptr);
  ~PhysicsTestRunner() override;  // stops and joins a running test
  PhysicsTestRunner(const PhysicsTestRunner&) = delete;
  PhysicsTestRunner& operator=(const PhysicsTestRunner&) = delete;

  // The hand at X_OH, closed at `joint_values` (its DOFs `dofs`), squeezed and pushed. False,
  // doing nothing, while a test runs.
  bool start(std::shared_ptr<const GraspProblem> problem, const Eigen::Isometry3d& X_OH,
             const Eigen::VectorXd& dofs, const Eigen::VectorXd& joint_values);
  // The running test ends soon with failure "stopped".
  void cancel();
  bool running() const { return worker_.joinable(); }

 signals:
  void finished(const evograsp::PhysicsResult& result,
                const std::vector<evograsp::PhysicsFrame>& frames);
  void failed(const QString& message);

 private:
  void done();

  std::thread worker_;
  StopToken stop_;
};

}  // namespace evograsp::ui
