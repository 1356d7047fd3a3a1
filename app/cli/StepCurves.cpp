#include "app/cli/StepCurves.h"

#include <algorithm>

namespace evograsp::cli {

namespace {

double valueAt(const StepCurve& c, double x) {
  const auto after = std::upper_bound(c.x.begin(), c.x.end(), x);
  const auto i = static_cast<std::size_t>(std::max<std::ptrdiff_t>(0, after - c.x.begin() - 1));
  return c.y[i];
}

}  // namespace

StepCurve meanStepCurve(const std::vector<StepCurve>& curves, std::size_t points) {
  std::vector<const StepCurve*> used;
  for (const StepCurve& c : curves)
    if (!c.x.empty() && c.x.size() == c.y.size()) used.push_back(&c);
  if (used.empty()) return {};
  double start = used.front()->x.front(), end = used.front()->x.back();
  for (const StepCurve* c : used) {
    start = std::max(start, c->x.front());
    end = std::max(end, c->x.back());
  }
  const std::size_t n = end > start ? std::max<std::size_t>(points, 2) : 1;
  StepCurve mean;
  for (std::size_t i = 0; i < n; ++i) {
    const double x =
        n == 1 ? start
               : start + (end - start) * static_cast<double>(i) / static_cast<double>(n - 1);
    double sum = 0.0;
    for (const StepCurve* c : used) sum += valueAt(*c, x);
    mean.x.push_back(x);
    mean.y.push_back(sum / static_cast<double>(used.size()));
  }
  return mean;
}

StepCurve stairs(const StepCurve& curve) {
  StepCurve out;
  for (std::size_t i = 0; i < curve.x.size(); ++i) {
    if (i > 0) {
      out.x.push_back(curve.x[i]);
      out.y.push_back(curve.y[i - 1]);
    }
    out.x.push_back(curve.x[i]);
    out.y.push_back(curve.y[i]);
  }
  return out;
}

}  // namespace evograsp::cli
