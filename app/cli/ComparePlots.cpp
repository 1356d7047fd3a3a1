#include "app/cli/ComparePlots.h"

#include <cctype>
#include <cmath>
#include <tuple>
#include <utility>

#include "app/cli/StepCurves.h"
#include "core/Errors.h"

#ifdef EVOGRASP_CLI_PLOTS
#include "ui/ComparisonPlot.h"
#endif

namespace evograsp::cli {

namespace {

StepCurve evaluationCurve(const RunRow& row) {
  StepCurve c;
  for (std::size_t i = 0; i < row.curves.size(); ++i)
    if (std::isfinite(row.curves.best[i])) {
      c.x.push_back(static_cast<double>(row.curves.evaluations[i]));
      c.y.push_back(row.curves.best[i]);
    }
  return c;
}

StepCurve secondsCurve(const RunRow& row) {
  StepCurve c;
  for (const TimePoint& p : row.time_curve) {
    c.x.push_back(p.seconds);
    c.y.push_back(p.best);
  }
  return c;
}

}  // namespace

std::string plotStem(const ModelPair& pair) {
  std::string stem = pair.hand + "-" + pair.object;
  for (char& c : stem)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-' && c != '_' && c != '.') c = '_';
  return stem;
}

std::vector<std::filesystem::path> writeComparePlots(const std::vector<RunRow>& rows,
                                                     const std::vector<ModelPair>& pairs,
                                                     const CompareOptions& options,
                                                     const std::string& energy_label) {
#ifdef EVOGRASP_CLI_PLOTS
  std::vector<ui::LinePlot> plots;
  for (std::size_t p = 0; p < pairs.size(); ++p) {
    ui::LinePlot by_evaluations, by_seconds;
    for (const std::string& planner : options.planners) {
      std::vector<StepCurve> evaluations, seconds;
      for (const RunRow& row : rows)
        if (row.ok() && row.spec.pair == p && row.spec.planner == planner) {
          evaluations.push_back(evaluationCurve(row));
          seconds.push_back(secondsCurve(row));
        }
      const std::string name = planner + " (" + std::to_string(evaluations.size()) + " runs)";
      for (auto [plot, curves] :
           {std::pair{&by_evaluations, &evaluations}, std::pair{&by_seconds, &seconds}}) {
        const StepCurve mean = stairs(meanStepCurve(*curves));
        if (!mean.x.empty()) plot->series.push_back({name, mean.x, mean.y});
      }
    }
    const std::string stem = (options.out_dir / plotStem(pairs[p])).string();
    const std::string title = pairs[p].hand + " / " + pairs[p].object + ": mean best energy";
    for (auto [plot, x_label, suffix] :
         {std::tuple{&by_evaluations, "evaluations", "-evaluations.png"},
          std::tuple{&by_seconds, "seconds (search)", "-seconds.png"}}) {
      if (plot->series.empty()) continue;
      plot->title = title;
      plot->x_label = x_label;
      plot->y_label = energy_label;
      plot->width = options.plot_width;
      plot->height = options.plot_height;
      plot->file = stem + suffix;
      plots.push_back(*plot);
    }
  }
  try {
    ui::writeLinePlots(plots);
  } catch (const std::exception& e) {
    throw Error(e.what());
  }
  std::vector<std::filesystem::path> files;
  for (const ui::LinePlot& plot : plots) files.emplace_back(plot.file);
  return files;
#else
  (void)rows, (void)pairs, (void)options, (void)energy_label;
  return {};
#endif
}

}  // namespace evograsp::cli
