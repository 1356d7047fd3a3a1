#pragma once

#include <Eigen/Core>
#include <QDialog>
#include <vector>

#include "core/model/EigenGraspBasis.h"

class QSlider;
class QLabel;
class QVBoxLayout;

namespace evograsp::ui {

// One slider per eigengrasp amplitude, over the basis's amplitude limits. Moving a slider
// reports the amplitudes at once so the hand follows live.
class EigengraspDialog final : public QDialog {
  Q_OBJECT

 public:
  static constexpr int kSteps = 1000;  // slider resolution over each amplitude range

  explicit EigengraspDialog(QWidget* parent = nullptr);

  void setBasis(const EigenGraspBasis& basis);
  // Moves the sliders without reporting (the hand is already there).
  void setAmplitudes(const Eigen::VectorXd& amplitudes);
  Eigen::VectorXd amplitudes() const;
  int sliderCount() const { return static_cast<int>(sliders_.size()); }
  QSlider* slider(int i) const { return sliders_[static_cast<std::size_t>(i)]; }

 signals:
  void amplitudesChanged(const Eigen::VectorXd& amplitudes);

 private:
  double valueOf(int i) const;
  void updateLabel(int i);

  Eigen::VectorXd min_, max_;
  std::vector<QSlider*> sliders_;
  std::vector<QLabel*> labels_;
  QVBoxLayout* rows_;
  bool quiet_ = false;
};

}  // namespace evograsp::ui
