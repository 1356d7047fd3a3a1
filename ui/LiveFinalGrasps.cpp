#include "ui/LiveFinalGrasps.h"

#include <exception>
#include <iostream>

#include "core/parallel/ThreadPool.h"
#include "core/planners/FinalGraspStage.h"

namespace evograsp::ui {

LiveFinalGrasps::LiveFinalGrasps(QObject* parent)
    : QObject(parent), worker_([this] { work(); }) {}

LiveFinalGrasps::~LiveFinalGrasps() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    quit_ = true;
    pending_.reset();
  }
  wake_.notify_all();
  worker_.join();
}

void LiveFinalGrasps::submit(std::shared_ptr<const GraspProblem> problem,
                             std::vector<ScoredState> best) {
  if (!problem || best.empty()) return;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    pending_ = Request{std::move(problem), std::move(best), epoch_};
  }
  wake_.notify_all();
}

void LiveFinalGrasps::cancel() {
  std::lock_guard<std::mutex> lock(mutex_);
  pending_.reset();
  ++epoch_;
}

void LiveFinalGrasps::work() {
  // One thread: the planner keeps the other cores.
  ThreadPool pool(1);
  FinalStageOptions options;
  options.count = kCount;
  options.candidates = kCount;
  options.refine_steps = 0;
  options.refine_rounds = 0;
  for (;;) {
    Request request;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      wake_.wait(lock, [this] { return quit_ || pending_.has_value(); });
      if (quit_) return;
      request = std::move(*pending_);
      pending_.reset();
    }
    std::vector<RankedFinalGrasp> grasps;
    try {
      grasps = finalGraspsOf(*request.problem, request.problem->space(), request.best, options, 1,
                             RandomKind::LEcuyer, pool);
    } catch (const std::exception& e) {
      // A preview only (the plan's own final stage reports to the user), but not silently.
      std::cerr << "live final grasps: " << e.what() << "\n";
      continue;
    }
    deliver(std::move(grasps), request.epoch);
  }
}

void LiveFinalGrasps::deliver(std::vector<RankedFinalGrasp> grasps, std::uint64_t epoch) {
  QMetaObject::invokeMethod(
      this,
      [this, epoch, grasps = std::move(grasps)] {
        {
          std::lock_guard<std::mutex> lock(mutex_);
          if (epoch != epoch_) return;
        }
        emit ready(grasps);
      },
      Qt::QueuedConnection);
}

}  // namespace evograsp::ui
