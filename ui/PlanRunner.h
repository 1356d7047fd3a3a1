#pragma once

#include <QObject>
#include <QString>
#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>

#include "core/evaluation/GraspProblem.h"
#include "core/planners/PlanTypes.h"
#include "ui/PlannerSettings.h"

class QThread;

namespace evograsp::ui {

// What the GUI sees of a running plan: the latest snapshot and the curve points recorded since
// the previous progress report (the observer records one point per generation even when it does
// not report, so the chart misses nothing).
struct PlanProgress {
  PlanSnapshot snapshot;
  PerformanceCurves new_points;
};

// Runs one of the core planners on its own QThread and reports to the GUI thread through queued
// calls. Reports are throttled to kMaxReportsPerSecond and never queue up: a new one is sent only
// after the previous one was delivered, so a slow redraw cannot fall behind a fast planner.
class PlanRunner : public QObject {
  Q_OBJECT

 public:
  static constexpr int kMaxReportsPerSecond = 30;

  explicit PlanRunner(QObject* parent = nullptr);
  ~PlanRunner() override;  // stops a running plan and joins its thread

  bool running() const { return thread_ != nullptr; }
  bool paused() const;

  // False (and nothing happens) when a plan is already running.
  bool start(std::shared_ptr<const GraspProblem> problem, const PlannerSettings& settings);
  // The planner waits inside its observer, i.e. between generations.
  void setPaused(bool paused);
  // Asks the planner to return soon; finished() follows with what it found.
  void stop();
  // stop() and deliver finished()/failed() before returning: for closing and reloading.
  void stopAndWait();

 signals:
  void started();
  void progress(const evograsp::ui::PlanProgress& progress);
  void finished(const evograsp::PlanResult& result);
  void failed(const QString& message);

 private:
  class Observer;
  struct Outcome {
    std::optional<PlanResult> result;
    std::string error;
    std::optional<PlanProgress> last;  // the final generation, which throttling may have skipped
  };

  void run(std::shared_ptr<const GraspProblem> problem, PlannerSettings settings,
           std::uint64_t run_id);
  void deliver(PlanProgress progress, std::uint64_t run_id);
  void collect();  // GUI thread: joins the finished thread and emits its outcome once

  QThread* thread_ = nullptr;
  StopToken stop_;
  mutable std::mutex mutex_;  // guards paused_ and outcome_
  std::condition_variable resume_;
  bool paused_ = false;
  Outcome outcome_;
  std::atomic<bool> report_in_flight_{false};
  // GUI thread only. Reports queued by a run that stopAndWait() already collected must not
  // reach the next run's receivers.
  std::uint64_t run_id_ = 0;
};

}  // namespace evograsp::ui

Q_DECLARE_METATYPE(evograsp::ui::PlanProgress)
Q_DECLARE_METATYPE(evograsp::PlanResult)
