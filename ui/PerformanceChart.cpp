#include "ui/PerformanceChart.h"

#include <QtCharts/QChart>
#include <QtCharts/QLineSeries>
#include <QtCharts/QValueAxis>
#include <algorithm>
#include <cmath>

namespace evograsp::ui {

using namespace QtCharts;

PerformanceChart::PerformanceChart(QWidget* parent)
    : QChartView(parent),
      best_(new QLineSeries),
      online_(new QLineSeries),
      offline_(new QLineSeries),
      x_(new QValueAxis),
      y_(new QValueAxis) {
  setObjectName("performanceChart");
  auto* chart = new QChart;
  best_->setName(tr("best energy"));
  online_->setName(tr("on-line performance"));
  offline_->setName(tr("off-line performance"));
  x_->setTitleText(tr("evaluations"));
  x_->setLabelFormat("%.0f");
  y_->setTitleText(tr("energy"));
  // The axis is too short for the sentence; the chart's title has room.
  chart->setTitle(tr("Energy: lower is better"));
  chart->addAxis(x_, Qt::AlignBottom);
  chart->addAxis(y_, Qt::AlignLeft);
  for (QLineSeries* s : {best_, online_, offline_}) {
    chart->addSeries(s);
    s->attachAxis(x_);
    s->attachAxis(y_);
  }
  chart->legend()->setAlignment(Qt::AlignBottom);
  setChart(chart);
  setRenderHint(QPainter::Antialiasing);
  setMinimumSize(440, 260);
  clear();
}

void PerformanceChart::clear() {
  for (QLineSeries* s : {best_, online_, offline_}) s->clear();
  empty_ = true;
  x_max_ = 0.0;
  // Whole evaluation counts on the ticks even before the first point (0..1 would read
  // "0 0 1 1 1").
  x_->setRange(0, 100);
  y_->setRange(0, 1);
}

void PerformanceChart::append(const PerformanceCurves& c) {
  QList<QPointF> best, online, offline;
  for (std::size_t i = 0; i < c.evaluations.size(); ++i) {
    const double x = static_cast<double>(c.evaluations[i]);
    const double values[3] = {c.best[i], c.online[i], c.offline[i]};
    // Early generations may have no legal best yet; a chart cannot draw infinity.
    if (!std::isfinite(values[0]) || !std::isfinite(values[1]) || !std::isfinite(values[2]))
      continue;
    best.append({x, values[0]});
    online.append({x, values[1]});
    offline.append({x, values[2]});
    for (double y : values) {
      y_min_ = empty_ ? y : std::min(y_min_, y);
      y_max_ = empty_ ? y : std::max(y_max_, y);
      empty_ = false;
    }
    x_max_ = x;
  }
  if (best.isEmpty()) return;
  best_->append(best);
  online_->append(online);
  offline_->append(offline);
  x_->setRange(0, std::max(100.0, x_max_));
  x_->applyNiceNumbers();
  const double pad = std::max(1e-9, 0.05 * (y_max_ - y_min_));
  y_->setRange(y_min_ - pad, y_max_ + pad);
}

int PerformanceChart::pointCount() const {
  return best_->count();
}

int PerformanceChart::onlinePointCount() const {
  return online_->count();
}

QString PerformanceChart::energyNote() const {
  return chart()->title();
}

}  // namespace evograsp::ui
