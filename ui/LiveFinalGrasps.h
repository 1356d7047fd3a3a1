#pragma once

#include <QObject>
#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

#include "core/evaluation/GraspProblem.h"
#include "core/planners/PlanTypes.h"

namespace evograsp::ui {

// Closes the best pre-grasps of a running plan into final grasps while the plan goes on, so the
// view can show them with their ε and ν as generations advance. The work runs on a thread of its
// own, never on the GUI thread; requests coalesce, so only the latest best list is worked on and
// a slow final-grasp stage cannot fall behind the planner. Results come back on the GUI thread.
class LiveFinalGrasps final : public QObject {
  Q_OBJECT

 public:
  // Final grasps per request: the first distinct pre-grasps, closed as they are (no refinement,
  // which the plan's own final stage does at the end).
  static constexpr int kCount = 3;

  explicit LiveFinalGrasps(QObject* parent = nullptr);
  ~LiveFinalGrasps() override;  // joins the worker
  LiveFinalGrasps(const LiveFinalGrasps&) = delete;
  LiveFinalGrasps& operator=(const LiveFinalGrasps&) = delete;

  // The best list (best first) of a plan on `problem`; replaces any request still waiting.
  void submit(std::shared_ptr<const GraspProblem> problem, std::vector<ScoredState> best);
  // Drops the waiting request; a result still being computed is not delivered.
  void cancel();

 signals:
  void ready(const std::vector<evograsp::RankedFinalGrasp>& grasps);

 private:
  struct Request {
    std::shared_ptr<const GraspProblem> problem;
    std::vector<ScoredState> best;
    std::uint64_t epoch = 0;
  };
  void work();
  void deliver(std::vector<RankedFinalGrasp> grasps, std::uint64_t epoch);

  std::mutex mutex_;
  std::condition_variable wake_;
  std::optional<Request> pending_;
  std::uint64_t epoch_ = 0;  // bumped by cancel(): results of earlier requests are stale
  bool quit_ = false;
  std::thread worker_;  // last: starts once the members above exist
};

}  // namespace evograsp::ui
