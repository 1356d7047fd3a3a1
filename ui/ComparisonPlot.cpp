#include "ui/ComparisonPlot.h"

#include <QApplication>
#include <QGraphicsScene>
#include <QImage>
#include <QPainter>
#include <QtCharts/QChart>
#include <QtCharts/QLineSeries>
#include <QtCharts/QValueAxis>
#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>

namespace evograsp::ui {

using namespace QtCharts;

namespace {

// The axis range of the finite values, padded so no line lies on the frame.
std::pair<double, double> paddedRange(const std::vector<PlotSeries>& series, bool x_axis) {
  double lo = INFINITY, hi = -INFINITY;
  for (const PlotSeries& s : series)
    for (double v : x_axis ? s.x : s.y)
      if (std::isfinite(v)) {
        lo = std::min(lo, v);
        hi = std::max(hi, v);
      }
  if (!(lo <= hi)) return {0.0, 1.0};
  if (x_axis) return {std::min(0.0, lo), hi > 0.0 ? hi : lo + 1.0};
  const double pad = std::max(1e-9, 0.05 * (hi - lo));
  return {lo - pad, hi + pad};
}

QChart* makeChart(const LinePlot& plot) {
  auto* chart = new QChart;
  chart->setTitle(QString::fromStdString(plot.title));
  auto* x = new QValueAxis;
  auto* y = new QValueAxis;
  x->setTitleText(QString::fromStdString(plot.x_label));
  y->setTitleText(QString::fromStdString(plot.y_label));
  x->setLabelFormat("%g");
  y->setLabelFormat("%g");
  chart->addAxis(x, Qt::AlignBottom);
  chart->addAxis(y, Qt::AlignLeft);
  for (const PlotSeries& s : plot.series) {
    auto* line = new QLineSeries;
    line->setName(QString::fromStdString(s.name));
    QList<QPointF> points;
    for (std::size_t i = 0; i < std::min(s.x.size(), s.y.size()); ++i)
      if (std::isfinite(s.x[i]) && std::isfinite(s.y[i])) points.append({s.x[i], s.y[i]});
    line->append(points);
    chart->addSeries(line);
    line->attachAxis(x);
    line->attachAxis(y);
    QPen pen = line->pen();
    pen.setWidthF(2.0);
    line->setPen(pen);
  }
  const auto [x0, x1] = paddedRange(plot.series, true);
  const auto [y0, y1] = paddedRange(plot.series, false);
  x->setRange(x0, x1);
  y->setRange(y0, y1);
  // Round tick values (0, 500, 1000 rather than 0, 470.35, ...); the range may grow a little.
  x->applyNiceNumbers();
  y->applyNiceNumbers();
  chart->legend()->setAlignment(Qt::AlignBottom);
  return chart;
}

bool writePlot(const LinePlot& plot) {
  QGraphicsScene scene;
  QChart* chart = makeChart(plot);  // the scene owns it
  scene.addItem(chart);
  const QRectF frame(0, 0, plot.width, plot.height);
  chart->setGeometry(frame);
  scene.setSceneRect(frame);
  // The chart lays out its plot area and axes in posted events.
  QCoreApplication::processEvents();
  QImage image(plot.width, plot.height, QImage::Format_ARGB32);
  image.fill(Qt::white);
  QPainter painter(&image);
  painter.setRenderHint(QPainter::Antialiasing);
  scene.render(&painter, frame, frame);
  painter.end();
  return image.save(QString::fromStdString(plot.file), "PNG");
}

}  // namespace

void writeLinePlots(const std::vector<LinePlot>& plots) {
  if (plots.empty()) return;
  std::unique_ptr<QApplication> app;
  // Charts are widgets' graphics items, so they need a QApplication; a PNG needs no window,
  // and the offscreen platform works with or without a display.
  int argc = 1;
  char name[] = "evograsp-plot";
  char* argv[] = {name, nullptr};
  if (!QCoreApplication::instance()) {
    if (!qEnvironmentVariableIsSet("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
    app = std::make_unique<QApplication>(argc, argv);
  }
  std::string failed;
  for (const LinePlot& plot : plots)
    if (!writePlot(plot)) failed += (failed.empty() ? "" : ", ") + plot.file;
  if (!failed.empty()) throw std::runtime_error("cannot write the plot PNG(s): " + failed);
}

}  // namespace evograsp::ui
