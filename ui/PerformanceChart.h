#pragma once

#include <QtCharts/QChartView>

#include "core/planners/PlanTypes.h"

namespace QtCharts {
class QLineSeries;
class QValueAxis;
}  // namespace QtCharts

namespace evograsp::ui {

// Best energy and De Jong's on-line / off-line performance over evaluations, growing as the
// planner reports.
class PerformanceChart final : public QtCharts::QChartView {
  Q_OBJECT

 public:
  explicit PerformanceChart(QWidget* parent = nullptr);

  void clear();
  void append(const PerformanceCurves& points);
  void setCurves(const PerformanceCurves& curves) {
    clear();
    append(curves);
  }
  int pointCount() const;
  int onlinePointCount() const;
  QString energyNote() const;  // the chart's title: which way is better

 private:
  QtCharts::QLineSeries* best_;
  QtCharts::QLineSeries* online_;
  QtCharts::QLineSeries* offline_;
  QtCharts::QValueAxis* x_;
  QtCharts::QValueAxis* y_;
  double x_max_ = 0.0, y_min_ = 0.0, y_max_ = 0.0;
  bool empty_ = true;
};

}  // namespace evograsp::ui
