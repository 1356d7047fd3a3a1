#include "ui/PlanRunner.h"

#include <QThread>
#include <algorithm>
#include <chrono>

#include "core/Errors.h"
#include "core/planners/Planning.h"

namespace evograsp::ui {

// Lives on the planner thread. Records the curves every generation, honours pause, and hands a
// report to the runner when the throttle allows.
class PlanRunner::Observer final : public PlanObserver {
 public:
  Observer(PlanRunner& runner, std::uint64_t run_id) : runner_(runner), run_id_(run_id) {}

  void onSnapshot(const PlanSnapshot& s) override {
    for (const CurvePoint& p : s.new_points) curves_.append(p);
    last_ = s;
    last_.elapsed_s -= paused_s_;
    {
      std::unique_lock<std::mutex> lock(runner_.mutex_);
      if (runner_.paused_) {
        const auto paused_at = std::chrono::steady_clock::now();
        runner_.resume_.wait(lock,
                             [&] { return !runner_.paused_ || runner_.stop_.stopRequested(); });
        paused_s_ +=
            std::chrono::duration<double>(std::chrono::steady_clock::now() - paused_at).count();
      }
    }
    const auto now = std::chrono::steady_clock::now();
    if (now - last_report_ < std::chrono::milliseconds(1000 / kMaxReportsPerSecond)) return;
    if (runner_.report_in_flight_.load()) return;
    last_report_ = now;
    runner_.report_in_flight_.store(true);
    runner_.deliver(takeProgress(), run_id_);
  }

  // Everything not yet reported, including the latest snapshot.
  PlanProgress takeProgress() {
    PlanProgress p;
    p.snapshot = last_;
    const auto tail = [&](const auto& v) {
      return std::decay_t<decltype(v)>(v.begin() + static_cast<long>(sent_), v.end());
    };
    p.new_points.evaluations = tail(curves_.evaluations);
    p.new_points.best = tail(curves_.best);
    p.new_points.online = tail(curves_.online);
    p.new_points.offline = tail(curves_.offline);
    sent_ = curves_.best.size();
    return p;
  }
  bool seenAny() const { return !curves_.best.empty(); }
  // Time spent paused, which the planner's clock counts and a user does not.
  double pausedSeconds() const { return paused_s_; }

 private:
  PlanRunner& runner_;
  std::uint64_t run_id_;
  PerformanceCurves curves_;
  std::size_t sent_ = 0;
  PlanSnapshot last_;
  std::chrono::steady_clock::time_point last_report_{};
  double paused_s_ = 0.0;
};

PlanRunner::PlanRunner(QObject* parent) : QObject(parent) {
  qRegisterMetaType<evograsp::ui::PlanProgress>();
  qRegisterMetaType<evograsp::PlanResult>();
}

PlanRunner::~PlanRunner() {
  // Signals from a dying object would reach half-destroyed receivers: join quietly.
  blockSignals(true);
  stopAndWait();
}

bool PlanRunner::paused() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return paused_;
}

bool PlanRunner::start(std::shared_ptr<const GraspProblem> problem,
                       const PlannerSettings& settings) {
  if (thread_ || !problem) return false;
  stop_.reset();
  {
    std::lock_guard<std::mutex> lock(mutex_);
    paused_ = false;
    outcome_ = {};
  }
  report_in_flight_.store(false);
  const std::uint64_t id = ++run_id_;
  thread_ = QThread::create([this, problem, settings, id] { run(problem, settings, id); });
  thread_->setObjectName("planner");
  thread_->start();
  emit started();
  return true;
}

void PlanRunner::setPaused(bool paused) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    paused_ = paused;
  }
  resume_.notify_all();
}

void PlanRunner::stop() {
  stop_.requestStop();
  resume_.notify_all();  // a paused planner must wake up to see the request
}

void PlanRunner::stopAndWait() {
  if (!thread_) return;
  stop();
  collect();
}

void PlanRunner::run(std::shared_ptr<const GraspProblem> problem, PlannerSettings settings,
                     std::uint64_t run_id) {
  Observer observer(*this, run_id);
  Outcome outcome;
  try {
    // The same request and the same core entry point as `evograsp-cli plan`.
    outcome.result = plan(*problem, settings.request(), &observer, &stop_);
    outcome.result->seconds = std::max(0.0, outcome.result->seconds - observer.pausedSeconds());
  } catch (const std::exception& e) {
    outcome.error = e.what();
  }
  if (observer.seenAny()) outcome.last = observer.takeProgress();
  {
    std::lock_guard<std::mutex> lock(mutex_);
    outcome_ = std::move(outcome);
  }
  QMetaObject::invokeMethod(
      this,
      [this, run_id] {
        if (run_id == run_id_) collect();
      },
      Qt::QueuedConnection);
}

void PlanRunner::deliver(PlanProgress p, std::uint64_t run_id) {
  // Runs on the planner thread; the lambda runs on the runner's (GUI) thread.
  QMetaObject::invokeMethod(
      this,
      [this, run_id, p = std::move(p)] {
        if (run_id != run_id_ || !thread_) return;
        report_in_flight_.store(false);
        emit progress(p);
      },
      Qt::QueuedConnection);
}

void PlanRunner::collect() {
  if (!thread_) return;  // already collected by stopAndWait()
  thread_->wait();
  delete thread_;
  thread_ = nullptr;
  Outcome outcome;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    outcome = std::move(outcome_);
    outcome_ = {};
    paused_ = false;
  }
  if (outcome.last) emit progress(*outcome.last);
  if (outcome.result)
    emit finished(*outcome.result);
  else
    emit failed(QString::fromStdString(outcome.error));
}

}  // namespace evograsp::ui
