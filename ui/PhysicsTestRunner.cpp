#include "ui/PhysicsTestRunner.h"

namespace evograsp::ui {

PhysicsTestRunner::PhysicsTestRunner(QObject* parent) : QObject(parent) {
  qRegisterMetaType<evograsp::PhysicsResult>("evograsp::PhysicsResult");
  qRegisterMetaType<std::vector<evograsp::PhysicsFrame>>("std::vector<evograsp::PhysicsFrame>");
}

PhysicsTestRunner::~PhysicsTestRunner() {
  stop_.requestStop();
  if (worker_.joinable()) worker_.join();
}

bool PhysicsTestRunner::start(std::shared_ptr<const GraspProblem> problem,
                              const Eigen::Isometry3d& X_OH, const Eigen::VectorXd& dofs,
                              const Eigen::VectorXd& joint_values) {
  if (running() || !problem) return false;
  stop_.reset();
  worker_ = std::thread([this, problem, X_OH, dofs, joint_values] {
    try {
      const PhysicsScene scene(problem->hand(), problem->object(), PhysicsParameters{});
      auto frames = std::make_shared<std::vector<PhysicsFrame>>();
      PhysicsHooks hooks;
      hooks.stop = &stop_;
      hooks.record = [&frames](const PhysicsFrame& f) { frames->push_back(f); };
      PhysicsResult result = scene.simulate(X_OH, dofs, dofs, &joint_values, hooks);
      QMetaObject::invokeMethod(
          this,
          [this, result = std::move(result), frames] {
            done();
            emit finished(result, *frames);
          },
          Qt::QueuedConnection);
    } catch (const std::exception& e) {
      const QString message = QString::fromStdString(e.what());
      QMetaObject::invokeMethod(
          this,
          [this, message] {
            done();
            emit failed(message);
          },
          Qt::QueuedConnection);
    }
  });
  return true;
}

void PhysicsTestRunner::cancel() {
  stop_.requestStop();
}

// On the GUI thread, once the worker has nothing left to do but return.
void PhysicsTestRunner::done() {
  if (worker_.joinable()) worker_.join();
}

}  // namespace evograsp::ui
