#include "ui/EigengraspDialog.h"

#include <QGridLayout>
#include <QLabel>
#include <QLocale>
#include <QSlider>
#include <QVBoxLayout>
#include <cmath>

namespace evograsp::ui {

EigengraspDialog::EigengraspDialog(QWidget* parent) : QDialog(parent), rows_(new QVBoxLayout) {
  setObjectName("eigengraspDialog");
  setWindowTitle(tr("Eigengrasps"));
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(new QLabel(tr("Amplitude of each eigengrasp; the hand follows.")));
  layout->addLayout(rows_);
  layout->addStretch();
}

void EigengraspDialog::setBasis(const EigenGraspBasis& basis) {
  for (QSlider* s : sliders_) s->parentWidget()->deleteLater();
  sliders_.clear();
  labels_.clear();
  min_ = basis.amplitude_min;
  max_ = basis.amplitude_max;
  for (int i = 0; i < basis.count(); ++i) {
    auto* row = new QWidget;
    auto* grid = new QGridLayout(row);
    grid->setContentsMargins(0, 0, 0, 0);
    auto* slider = new QSlider(Qt::Horizontal);
    slider->setObjectName(QStringLiteral("eigengrasp%1").arg(i));
    slider->setRange(0, kSteps);
    slider->setMinimumWidth(240);
    auto* value = new QLabel;
    value->setMinimumWidth(60);
    grid->addWidget(new QLabel(tr("EG %1").arg(i)), 0, 0);
    grid->addWidget(slider, 0, 1);
    grid->addWidget(value, 0, 2);
    rows_->addWidget(row);
    sliders_.push_back(slider);
    labels_.push_back(value);
    connect(slider, &QSlider::valueChanged, this, [this, i] {
      updateLabel(i);
      if (!quiet_) emit amplitudesChanged(amplitudes());
    });
  }
  setAmplitudes(Eigen::VectorXd(0.5 * (min_ + max_)));
}

void EigengraspDialog::setAmplitudes(const Eigen::VectorXd& a) {
  quiet_ = true;
  for (int i = 0; i < sliderCount() && i < a.size(); ++i) {
    const double width = max_[i] - min_[i];
    const double t = width > 0 ? (a[i] - min_[i]) / width : 0.0;
    slider(i)->setValue(static_cast<int>(std::lround(std::clamp(t, 0.0, 1.0) * kSteps)));
    updateLabel(i);
  }
  quiet_ = false;
}

double EigengraspDialog::valueOf(int i) const {
  return min_[i] + (max_[i] - min_[i]) * slider(i)->value() / static_cast<double>(kSteps);
}

Eigen::VectorXd EigengraspDialog::amplitudes() const {
  Eigen::VectorXd a(sliderCount());
  for (int i = 0; i < sliderCount(); ++i) a[i] = valueOf(i);
  return a;
}

void EigengraspDialog::updateLabel(int i) {
  labels_[static_cast<std::size_t>(i)]->setText(QLocale::c().toString(valueOf(i), 'f', 3));
}

}  // namespace evograsp::ui
