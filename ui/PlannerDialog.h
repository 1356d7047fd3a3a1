#pragma once

#include <QDialog>
#include <memory>
#include <optional>
#include <vector>

#include "core/evaluation/GraspProblem.h"
#include "ui/PlanProgressText.h"
#include "ui/PlanRunner.h"
#include "ui/PlannerSettings.h"

class QComboBox;
class QLabel;
class QLineEdit;
class QProgressBar;
class QPushButton;
class QTableWidget;
class QGroupBox;

namespace evograsp::ui {

class PerformanceChart;
class ValidatedField;

// Laid out after GraspIt!'s EigenGrasp planner dialog: search settings on the left, controls
// and live progress below them, the best list and the performance chart on the right. It edits
// PlannerSettings and drives a PlanRunner; it never plans itself.
class PlannerDialog final : public QDialog {
  Q_OBJECT

 public:
  explicit PlannerDialog(QWidget* parent = nullptr);
  ~PlannerDialog() override;

  // The problem Start plans on; null disables Start. A new problem clears old results.
  void setProblem(std::shared_ptr<const GraspProblem> problem);

  // Valid only when fieldsValid(); throws InvalidArgument with the first reason otherwise.
  PlannerSettings settings() const;
  void setSettings(const PlannerSettings& settings);
  // The thesis's parameters, on every core (the thread count never changes a result).
  void restoreThesisDefaults();
  // Empty when every field is acceptable, else the first field's reason.
  QString firstProblem() const;
  bool fieldsValid() const { return firstProblem().isEmpty(); }

  // Results of the last run, or of a loaded session.
  const std::optional<PlanResult>& result() const { return result_; }
  void setResult(const PlanResult& result);

  PlanRunner& runner() { return *runner_; }
  bool running() const { return runner_->running(); }

  // For tests and scripts: the same as pressing the buttons.
  bool start();
  void togglePause();
  void stop();
  void reset();

  // Progress of the current (or last) run in its planner's unit, and its closing words: the
  // dialog and the 3D view's label show the same.
  ProgressReadout readout(const PlanSnapshot& snapshot) const;
  QString finishText(const PlanResult& result) const;

  QTableWidget* bestTable() const { return best_table_; }
  PerformanceChart* chart() const { return chart_; }
  QLabel* validationLabel() const { return validation_; }
  QLabel* statusLabel() const { return status_; }

 signals:
  // A best-list row was selected: put the hand in this pre-grasp state.
  void stateSelected(const std::vector<double>& state);
  // Forwarded from the runner, at most PlanRunner::kMaxReportsPerSecond times a second.
  void progressed(const evograsp::ui::PlanProgress& progress);
  void planStarted();
  void planFinished(const evograsp::PlanResult& result);
  void planFailed(const QString& message);
  void resultsCleared();
  void executeGraspRequested(const std::vector<double>& state);

 public slots:
  // Enables Execute grasp once a final-grasp implementation exists.
  void setFinalGraspAvailable(bool available);

 private:
  void buildUi();
  void updateControls();
  void onProgress(const PlanProgress& progress);
  void onFinished(const PlanResult& result);
  void onFailed(const QString& message);
  void fillBestTable();
  void clearProgress();
  // The settings of the last Start persist (QSettings) and come back with the next dialog; an
  // unreadable entry leaves the thesis defaults and says so in the status line.
  void rememberSettings(const PlannerSettings& settings) const;
  void restoreLastSettings();

  std::shared_ptr<const GraspProblem> problem_;
  PlanRunner* runner_;
  std::optional<PlanResult> result_;
  RunLimits limits_;
  bool final_grasp_available_ = false;

  QComboBox* planner_type_ = nullptr;
  QComboBox* energy_ = nullptr;
  QComboBox* contacts_ = nullptr;
  QGroupBox* ga_group_ = nullptr;
  QGroupBox* sa_group_ = nullptr;
  ValidatedField* population_ = nullptr;
  ValidatedField* pc_ = nullptr;
  ValidatedField* pm_ = nullptr;
  ValidatedField* alpha_ = nullptr;
  QComboBox* sampling_ = nullptr;
  QComboBox* mutation_ = nullptr;
  ValidatedField* k_sigma_ = nullptr;
  QLineEdit* elitists_ = nullptr;
  ValidatedField* sa_steps_ = nullptr;
  ValidatedField* generations_ = nullptr;
  ValidatedField* evaluations_ = nullptr;
  ValidatedField* time_limit_ = nullptr;
  ValidatedField* seed_ = nullptr;
  ValidatedField* threads_ = nullptr;
  std::vector<ValidatedField*> fields_;

  QLabel* validation_ = nullptr;
  QPushButton* defaults_button_ = nullptr;
  QPushButton* start_button_ = nullptr;
  QPushButton* pause_button_ = nullptr;
  QPushButton* stop_button_ = nullptr;
  QPushButton* reset_button_ = nullptr;
  QPushButton* execute_button_ = nullptr;

  QLabel* generation_ = nullptr;
  QLabel* evaluations_done_ = nullptr;
  QLabel* best_energy_ = nullptr;
  QLabel* elapsed_ = nullptr;
  QLabel* illegal_ = nullptr;
  QLabel* status_ = nullptr;
  QLabel* eta_ = nullptr;
  QLabel* rate_ = nullptr;
  QProgressBar* run_progress_ = nullptr;

  QTableWidget* best_table_ = nullptr;
  PerformanceChart* chart_ = nullptr;
};

}  // namespace evograsp::ui
