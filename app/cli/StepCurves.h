#pragma once

#include <cstddef>
#include <vector>

namespace evograsp::cli {

// A best-so-far curve, x ascending: its value at x is the y of the last point at or before x
// (the best found holds until the next point).
struct StepCurve {
  std::vector<double> x, y;
};

// The mean of the curves at `points` evenly spaced x, from the latest first point (where every
// curve has a value) to the latest last point (past its end a curve keeps its last value).
// Empty curves are left out; with none left the mean is empty.
StepCurve meanStepCurve(const std::vector<StepCurve>& curves, std::size_t points = 500);

// The same curve as a polyline of horizontal and vertical pieces, for drawing it step-wise.
StepCurve stairs(const StepCurve& curve);

}  // namespace evograsp::cli
