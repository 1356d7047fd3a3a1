#include "ui/PlanProgressText.h"

#include <QLocale>
#include <QObject>
#include <algorithm>

namespace evograsp::ui {

namespace {

QString seconds(double s) {
  return s < 10 ? QString::number(s, 'f', 1) + " s"
                : s < 120 ? QString::number(s, 'f', 0) + " s"
                          : QObject::tr("%1 min %2 s")
                                .arg(static_cast<long>(s) / 60)
                                .arg(static_cast<long>(s) % 60);
}

QString countOf(const RunLimits& limits, long count) {
  return QObject::tr("%1 %2%3")
      .arg(groupedNumber(count))
      .arg(limits.unit)
      .arg(count == 1 ? QString() : QStringLiteral("s"));
}

}  // namespace

QString groupedNumber(long value) {
  return QLocale(QLocale::English, QLocale::UnitedStates).toString(static_cast<qlonglong>(value));
}

RunLimits runLimits(const PlannerSettings& s) {
  RunLimits limits;
  limits.max_evaluations = s.max_evaluations;
  limits.time_limit_s = s.time_limit_s;
  switch (s.planner) {
    case PlannerKind::Genetic:
    case PlannerKind::Evo:
      limits.total = s.generations;
      break;
    case PlannerKind::Annealing:
      limits.unit = QStringLiteral("step");
      // The counter starts at K0; the snapshots count the steps after it.
      limits.total = std::max(0L, s.sa_steps - AnnealingParameters{}.k0);
      break;
    case PlannerKind::Random:
      limits.unit = QStringLiteral("evaluation");
      limits.counts_evaluations = true;
      limits.total = s.max_evaluations;
      break;
  }
  return limits;
}

ProgressReadout progressReadout(const RunLimits& limits, const PlanSnapshot& s) {
  ProgressReadout r;
  const long count = limits.counts_evaluations ? s.evaluations : s.generation;
  r.counter = limits.unit + " " + groupedNumber(count);
  if (limits.total > 0) r.counter += " / " + groupedNumber(limits.total);
  double fraction = -1;
  const auto consider = [&fraction](double f) { fraction = std::max(fraction, std::min(1.0, f)); };
  if (limits.total > 0) consider(static_cast<double>(count) / static_cast<double>(limits.total));
  if (limits.max_evaluations > 0)
    consider(static_cast<double>(s.evaluations) / static_cast<double>(limits.max_evaluations));
  if (limits.time_limit_s > 0) consider(s.elapsed_s / limits.time_limit_s);
  r.fraction = fraction;
  if (fraction > 0 && s.elapsed_s > 0)
    r.eta = QObject::tr("ETA %1").arg(seconds(s.elapsed_s * (1 - fraction) / fraction));
  if (s.elapsed_s > 0)
    r.rate = QObject::tr("%1 evaluations/s")
                 .arg(groupedNumber(static_cast<long>(static_cast<double>(s.evaluations) /
                                                      s.elapsed_s)));
  return r;
}

QString finishMessage(const RunLimits& limits, const PlanResult& r) {
  const long count = limits.counts_evaluations ? r.evaluations : r.generations;
  switch (r.stop_reason) {
    case StopReason::Generations:
    case StopReason::Steps:
      return QObject::tr("Finished: %1 in %2").arg(countOf(limits, count)).arg(seconds(r.seconds));
    case StopReason::Evaluations:
      return QObject::tr("Finished: %1 evaluations in %2")
          .arg(groupedNumber(r.evaluations))
          .arg(seconds(r.seconds));
    case StopReason::TimeLimit:
      return QObject::tr("Time limit reached after %1: %2")
          .arg(seconds(r.seconds))
          .arg(countOf(limits, count));
    case StopReason::TargetEnergy:
      return QObject::tr("Target energy reached after %1: %2")
          .arg(seconds(r.seconds))
          .arg(countOf(limits, count));
    case StopReason::StopRequested:
      break;
  }
  return QObject::tr("Stopped after %1; results kept").arg(seconds(r.seconds));
}

}  // namespace evograsp::ui
