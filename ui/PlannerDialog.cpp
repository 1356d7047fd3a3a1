#include "ui/PlannerDialog.h"

#include <QComboBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QLocale>
#include <QProgressBar>
#include <QPushButton>
#include <QSettings>
#include <QStandardItemModel>
#include <QTableWidget>
#include <QThread>
#include <QVBoxLayout>

#include <cmath>
#include <iostream>

#include "core/Errors.h"
#include "core/cache/BuildCache.h"
#include "ui/GraspActions.h"
#include "ui/PerformanceChart.h"
#include "ui/PlanProgressText.h"
#include "ui/ValidatedField.h"

namespace evograsp::ui {

namespace {

// The dialog's last settings, as a session stores them.
const char* kLastSettings = "planner/last";

QString number(double x, int precision = 6) {
  return std::isfinite(x) ? QLocale::c().toString(x, 'g', precision) : QStringLiteral("—");
}

// A search variable as the best list shows it: named with its unit, angles in degrees.
struct VariableColumn {
  QString header;
  double scale = 1.0;
};

VariableColumn variableColumn(int index, const std::string& name) {
  if (index < SearchSpace::kTheta) return {QString::fromStdString(name) + " mm", 1.0};
  if (index < SearchSpace::kFirstAmplitude) {
    const QString symbol = name == "theta"   ? "θ"
                           : name == "phi"   ? "φ"
                           : name == "alpha" ? "α"
                                             : QString::fromStdString(name);
    return {symbol + " °", 180.0 / M_PI};
  }
  return {QString::fromStdString(name).remove(' '), 1.0};
}

// Reasons are phrased once here so the field, the status line and the tests agree.
NumberValidator::Check within(const QString& name, double lo, double hi) {
  return [=](double v) {
    return v >= lo && v <= hi ? QString()
                              : QObject::tr("%1 must be within [%2, %3]").arg(name).arg(lo).arg(hi);
  };
}
NumberValidator::Check atLeast(const QString& name, double lo, const QString& unit = {}) {
  return [=](double v) {
    return v >= lo ? QString() : QObject::tr("%1 must be ≥ %2%3").arg(name).arg(lo).arg(unit);
  };
}

}  // namespace

PlannerDialog::PlannerDialog(QWidget* parent) : QDialog(parent), runner_(new PlanRunner(this)) {
  setObjectName("plannerDialog");
  setWindowTitle(tr("EigenGrasp planner"));
  buildUi();
  connect(runner_, &PlanRunner::progress, this, &PlannerDialog::onProgress);
  connect(runner_, &PlanRunner::finished, this, &PlannerDialog::onFinished);
  connect(runner_, &PlanRunner::failed, this, &PlannerDialog::onFailed);
  restoreThesisDefaults();
  restoreLastSettings();
  updateControls();
}

PlannerDialog::~PlannerDialog() {
  // The runner is a child and would be destroyed after this dialog's members: join first.
  runner_->blockSignals(true);
  runner_->stopAndWait();
}

void PlannerDialog::buildUi() {
  auto* search = new QGroupBox(tr("Search"));
  auto* search_form = new QFormLayout(search);
  planner_type_ = new QComboBox;
  planner_type_->setObjectName("plannerType");
  planner_type_->addItem(tr("Evolutionary annealing (default)"), "evo");
  planner_type_->addItem(tr("Genetic algorithm (thesis)"), "ga");
  planner_type_->addItem(tr("Simulated annealing (GraspIt!)"), "sa");
  planner_type_->addItem(tr("Random search"), "random");
  search_form->addRow(tr("Planner type"), planner_type_);
  energy_ = new QComboBox;
  energy_->setObjectName("energy");
  energy_->addItem(tr("Pre-grasp contact energy Q_pre"), "contact");
  energy_->addItem(tr("Final-grasp quality Q_final"), "final");
  if (auto* model = qobject_cast<QStandardItemModel*>(energy_->model())) {
    QStandardItem* item = model->item(1);
    item->setEnabled(false);
    item->setToolTip(tr(kNeedsFinalGrasp));
  }
  search_form->addRow(tr("Energy"), energy_);
  contacts_ = new QComboBox;
  contacts_->setObjectName("contacts");
  contacts_->addItem(tr("Auto-select (preset if the hand has them, else live)"), "");
  contacts_->addItem(tr("Preset: the hand file's virtual contacts"), "preset");
  contacts_->addItem(tr("Live: each link's closest point (GraspIt! CONTACT_LIVE)"), "live");
  contacts_->addItem(tr("Generated from the link geometry"), "auto");
  search_form->addRow(tr("Contacts"), contacts_);

  const auto field = [this](const QString& name, bool integer, NumberValidator::Check check,
                            const QString& help) {
    auto* f = new ValidatedField(name, integer, std::move(check), help);
    fields_.push_back(f);
    connect(f, &ValidatedField::validityChanged, this, &PlannerDialog::updateControls);
    return f;
  };

  ga_group_ = new QGroupBox(tr("Genetic algorithm"));
  auto* ga = new QFormLayout(ga_group_);
  population_ = field(
      "population", true,
      [](double v) {
        return v >= 2 && static_cast<long>(v) % 2 == 0 ? QString() : tr("n must be even ≥ 2");
      },
      tr("Individuals per generation; children come in pairs, so n is even"));
  pc_ = field("pc", false, within("p_c", 0, 1), tr("Crossover probability per pair"));
  pm_ = field("pm", false, within("p_m", 0, 1), tr("Mutation probability per gene"));
  alpha_ = field("alpha", false, atLeast("α", 0), tr("BLX-α interval extension"));
  sampling_ = new QComboBox;
  sampling_->setObjectName("sampling");
  const char* samplings[] = {"1: repeat until feasible",  "2: clip interval to range",
                             "3: half interval, clipped", "4: draw, then clamp",
                             "5: half interval, clamp",   "6: half interval, repeat"};
  for (int i = 0; i < 6; ++i) sampling_->addItem(tr(samplings[i]), i + 1);
  mutation_ = new QComboBox;
  mutation_->setObjectName("mutation");
  mutation_->addItem(tr("repeat (redraw until feasible)"), "repeat");
  mutation_->addItem(tr("truncate (clamp to range)"), "truncate");
  k_sigma_ = field(
      "kSigma", false, [](double v) { return v > 0 ? QString() : tr("K_σ must be > 0"); },
      tr("Mutation σ as a fraction of each variable's range"));
  elitists_ = new QLineEdit(QString::number(GeneticParameters::kElitists));
  elitists_->setObjectName("elitists");
  elitists_->setReadOnly(true);
  elitists_->setToolTip(tr("The thesis keeps the two best individuals; fixed"));
  ga->addRow(tr("Population n"), population_);
  ga->addRow(tr("Crossover p_c"), pc_);
  ga->addRow(tr("Mutation p_m"), pm_);
  ga->addRow(tr("BLX α"), alpha_);
  ga->addRow(tr("BLX sampling type"), sampling_);
  ga->addRow(tr("Mutation method"), mutation_);
  ga->addRow(tr("K_σ"), k_sigma_);
  ga->addRow(tr("Elitists"), elitists_);

  sa_group_ = new QGroupBox(tr("Simulated annealing"));
  auto* sa = new QFormLayout(sa_group_);
  const long k0 = AnnealingParameters{}.k0;
  sa_steps_ = field(
      "saSteps", true,
      [k0](double v) {
        return v > static_cast<double>(k0)
                   ? QString()
                   : tr("SA steps must be > %1 (the counter starts at K0)").arg(k0);
      },
      tr("GraspIt!'s step counter end; it starts at K0 = %1").arg(k0));
  sa->addRow(tr("Steps (counter end)"), sa_steps_);

  auto* termination = new QGroupBox(tr("Termination (0 = no limit)"));
  auto* term = new QFormLayout(termination);
  generations_ = field("generations", true, atLeast(tr("generations"), 0),
                       tr("GA generations; the thesis runs 5000"));
  evaluations_ = field("evaluations", true, atLeast(tr("evaluations"), 0),
                       tr("Energy evaluations of legal states (random search: its samples)"));
  time_limit_ =
      field("timeLimit", false, atLeast(tr("time limit"), 0, tr(" s")), tr("Wall time in seconds"));
  term->addRow(tr("Generations"), generations_);
  term->addRow(tr("Evaluations"), evaluations_);
  term->addRow(tr("Time limit (s)"), time_limit_);

  auto* run = new QGroupBox(tr("Run"));
  auto* run_form = new QFormLayout(run);
  seed_ = field("seed", true, atLeast(tr("seed"), 0), tr("Random seed; equal seeds, equal runs"));
  const int cores = std::max(1, QThread::idealThreadCount());
  threads_ =
      field("threads", true, within(tr("threads"), 0, 256),
            tr("Evaluation threads (0 = all %1 cores); results do not depend on it").arg(cores));
  run_form->addRow(tr("Seed"), seed_);
  run_form->addRow(tr("Threads"), threads_);

  validation_ = new QLabel;
  validation_->setObjectName("validationLabel");
  validation_->setStyleSheet("QLabel { color: #b00000; }");
  validation_->setWordWrap(true);

  defaults_button_ = new QPushButton(tr("Thesis defaults"));
  defaults_button_->setObjectName("defaultsButton");
  start_button_ = new QPushButton(tr("Start"));
  start_button_->setObjectName("startButton");
  pause_button_ = new QPushButton(tr("Pause"));
  pause_button_->setObjectName("pauseButton");
  stop_button_ = new QPushButton(tr("Stop"));
  stop_button_->setObjectName("stopButton");
  reset_button_ = new QPushButton(tr("Reset"));
  reset_button_->setObjectName("resetButton");
  connect(defaults_button_, &QPushButton::clicked, this, &PlannerDialog::restoreThesisDefaults);
  connect(start_button_, &QPushButton::clicked, this, [this] { start(); });
  connect(pause_button_, &QPushButton::clicked, this, &PlannerDialog::togglePause);
  connect(stop_button_, &QPushButton::clicked, this, &PlannerDialog::stop);
  connect(reset_button_, &QPushButton::clicked, this, &PlannerDialog::reset);
  auto* buttons = new QHBoxLayout;
  for (QPushButton* b :
       {defaults_button_, start_button_, pause_button_, stop_button_, reset_button_})
    buttons->addWidget(b);

  auto* progress = new QGroupBox(tr("Progress"));
  auto* progress_form = new QFormLayout(progress);
  const auto readoutLabel = [](const char* name) {
    auto* l = new QLabel(QStringLiteral("—"));
    l->setObjectName(name);
    l->setTextInteractionFlags(Qt::TextSelectableByMouse);
    return l;
  };
  generation_ = readoutLabel("generationLabel");
  evaluations_done_ = readoutLabel("evaluationsLabel");
  best_energy_ = readoutLabel("bestEnergyLabel");
  elapsed_ = readoutLabel("elapsedLabel");
  illegal_ = readoutLabel("illegalRepeatsLabel");
  status_ = readoutLabel("statusLabel");
  status_->setWordWrap(true);
  run_progress_ = new QProgressBar;
  run_progress_->setObjectName("runProgress");
  run_progress_->setRange(0, 1000);
  run_progress_->setTextVisible(false);
  eta_ = readoutLabel("etaLabel");
  rate_ = readoutLabel("rateLabel");
  progress_form->addRow(tr("Progress"), generation_);
  progress_form->addRow(QString(), run_progress_);
  progress_form->addRow(tr("Evaluations"), evaluations_done_);
  progress_form->addRow(tr("Best energy (lower is better)"), best_energy_);
  progress_form->addRow(tr("Elapsed (without pauses)"), elapsed_);
  progress_form->addRow(tr("Remaining"), eta_);
  progress_form->addRow(tr("Speed"), rate_);
  progress_form->addRow(tr("Illegal repeats"), illegal_);
  progress_form->addRow(tr("Status"), status_);

  auto* left = new QVBoxLayout;
  for (QWidget* w : {static_cast<QWidget*>(search), static_cast<QWidget*>(ga_group_),
                     static_cast<QWidget*>(sa_group_), static_cast<QWidget*>(termination),
                     static_cast<QWidget*>(run)})
    left->addWidget(w);
  left->addWidget(validation_);
  left->addLayout(buttons);
  left->addStretch();

  auto* best = new QGroupBox(tr("Best list"));
  auto* best_layout = new QVBoxLayout(best);
  best_table_ = new QTableWidget(0, 2);
  best_table_->setObjectName("bestTable");
  best_table_->setHorizontalHeaderLabels({tr("#"), tr("energy")});
  best_table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  best_table_->setSelectionMode(QAbstractItemView::SingleSelection);
  best_table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  best_table_->verticalHeader()->setVisible(false);
  best_table_->horizontalHeader()->setStretchLastSection(true);
  connect(best_table_, &QTableWidget::itemSelectionChanged, this, [this] {
    const int row = best_table_->currentRow();
    if (!result_ || row < 0 || row >= static_cast<int>(result_->best.size())) return;
    emit stateSelected(result_->best[static_cast<std::size_t>(row)].state);
    updateControls();
  });
  execute_button_ = new QPushButton(tr("Execute grasp"));
  execute_button_->setObjectName("executeGraspButton");
  connect(execute_button_, &QPushButton::clicked, this, [this] {
    const int row = best_table_->currentRow();
    if (result_ && row >= 0 && row < static_cast<int>(result_->best.size()))
      emit executeGraspRequested(result_->best[static_cast<std::size_t>(row)].state);
  });
  best_layout->addWidget(best_table_);
  best_layout->addWidget(execute_button_);
  chart_ = new PerformanceChart;

  // Progress heads the right column: the left one holds the settings, and the two stay about
  // as tall, so the dialog fits beside the main window on a laptop screen.
  auto* right = new QVBoxLayout;
  right->addWidget(progress);
  right->addWidget(best, 1);
  right->addWidget(chart_, 1);

  auto* main = new QHBoxLayout(this);
  main->addLayout(left);
  main->addLayout(right, 1);

  connect(planner_type_, qOverload<int>(&QComboBox::currentIndexChanged), this,
          &PlannerDialog::updateControls);
}

void PlannerDialog::setProblem(std::shared_ptr<const GraspProblem> problem) {
  if (problem != problem_) {
    problem_ = std::move(problem);
    result_.reset();
    best_table_->setRowCount(0);
    chart_->clear();
    clearProgress();
  }
  updateControls();
}

PlannerSettings PlannerDialog::settings() const {
  if (const QString why = firstProblem(); !why.isEmpty()) throw InvalidArgument(why.toStdString());
  PlannerSettings s;
  s.planner = parsePlannerName(planner_type_->currentData().toString().toStdString());
  s.energy = energy_->currentData().toString().toStdString();
  if (const QString mode = contacts_->currentData().toString(); !mode.isEmpty())
    s.contacts = parseContactMode(mode.toStdString());
  s.genetic.population = static_cast<int>(population_->integer());
  s.genetic.crossover_probability = pc_->number();
  s.genetic.mutation_probability = pm_->number();
  s.genetic.alpha = alpha_->number();
  s.genetic.sampling = parseBlxSampling(sampling_->currentData().toInt());
  s.genetic.mutation = parseMutationSampling(mutation_->currentData().toString().toStdString());
  s.genetic.k_sigma = k_sigma_->number();
  s.sa_steps = sa_steps_->integer();
  s.generations = generations_->integer();
  s.max_evaluations = evaluations_->integer();
  s.time_limit_s = time_limit_->number();
  s.seed = static_cast<std::uint64_t>(seed_->integer());
  s.threads = static_cast<int>(threads_->integer());
  s.genetic.threads = s.threads;
  return s;
}

void PlannerDialog::setSettings(const PlannerSettings& s) {
  planner_type_->setCurrentIndex(planner_type_->findData(QString(plannerName(s.planner))));
  const int energy = energy_->findData(QString::fromStdString(s.energy));
  energy_->setCurrentIndex(energy >= 0 ? energy : 0);
  const int contacts =
      contacts_->findData(s.contacts ? QString(contactModeName(*s.contacts)) : QString());
  contacts_->setCurrentIndex(contacts >= 0 ? contacts : 0);
  population_->setNumber(s.genetic.population);
  pc_->setNumber(s.genetic.crossover_probability);
  pm_->setNumber(s.genetic.mutation_probability);
  alpha_->setNumber(s.genetic.alpha);
  sampling_->setCurrentIndex(sampling_->findData(static_cast<int>(s.genetic.sampling)));
  mutation_->setCurrentIndex(mutation_->findData(QString(toString(s.genetic.mutation))));
  k_sigma_->setNumber(s.genetic.k_sigma);
  sa_steps_->setNumber(static_cast<double>(s.sa_steps));
  generations_->setNumber(static_cast<double>(s.generations));
  evaluations_->setNumber(static_cast<double>(s.max_evaluations));
  time_limit_->setNumber(s.time_limit_s);
  seed_->setNumber(static_cast<double>(s.seed));
  threads_->setNumber(s.threads);
  limits_ = runLimits(s);
  updateControls();
}

void PlannerDialog::restoreThesisDefaults() {
  // Every core: the thread count changes the speed, never the result.
  PlannerSettings s;
  s.threads = 0;
  s.genetic.threads = 0;
  setSettings(s);
}

void PlannerDialog::rememberSettings(const PlannerSettings& s) const {
  if (!problem_) return;
  nlohmann::json j = {{"planner", plannerName(s.planner)},
                      {"seed", s.seed},
                      {"contacts", s.contacts ? contactModeName(*s.contacts) : ""},
                      {"parameters", parametersJson(s, problem_->space())}};
  QSettings().setValue(kLastSettings, QString::fromStdString(j.dump()));
}

void PlannerDialog::restoreLastSettings() {
  const QString saved = QSettings().value(kLastSettings).toString();
  if (saved.isEmpty()) return;
  try {
    const nlohmann::json j = nlohmann::json::parse(saved.toStdString());
    PlannerSettings s = settingsFromJson(j.at("planner").get<std::string>(), j.at("parameters"),
                                         j.at("seed").get<std::uint64_t>());
    if (const std::string mode = j.value("contacts", std::string()); !mode.empty())
      s.contacts = parseContactMode(mode);
    setSettings(s);
  } catch (const std::exception& e) {
    // A preference, not a result: the thesis defaults stand, and the user is told.
    status_->setText(tr("last settings not restored (%1); thesis defaults")
                         .arg(QString::fromStdString(e.what())));
  }
}

ProgressReadout PlannerDialog::readout(const PlanSnapshot& snapshot) const {
  return progressReadout(limits_, snapshot);
}

QString PlannerDialog::finishText(const PlanResult& result) const {
  return finishMessage(limits_, result);
}

QString PlannerDialog::firstProblem() const {
  const bool ga = planner_type_->currentData().toString() == "ga";
  const bool sa = planner_type_->currentData().toString() == "sa";
  for (const ValidatedField* f : fields_) {
    // Parameters of a planner that is not chosen are greyed out and do not block Start.
    if (!ga && f->parentWidget() == ga_group_) continue;
    if (!sa && f->parentWidget() == sa_group_) continue;
    if (!f->valid()) return f->reason();
  }
  return {};
}

void PlannerDialog::updateControls() {
  const bool running = runner_->running();
  const QString problem = firstProblem();
  validation_->setText(problem);
  validation_->setVisible(!problem.isEmpty());
  const QString kind = planner_type_->currentData().toString();
  ga_group_->setEnabled(!running && kind == "ga");
  sa_group_->setEnabled(!running && kind == "sa");
  for (ValidatedField* f : fields_)
    if (f->parentWidget() != ga_group_ && f->parentWidget() != sa_group_) f->setEnabled(!running);
  planner_type_->setEnabled(!running);
  energy_->setEnabled(!running);
  contacts_->setEnabled(!running);
  defaults_button_->setEnabled(!running);
  start_button_->setEnabled(!running && problem.isEmpty() && problem_ != nullptr);
  start_button_->setToolTip(problem_ == nullptr ? tr("Load a hand and an object first") : problem);
  pause_button_->setEnabled(running);
  pause_button_->setText(running && runner_->paused() ? tr("Resume") : tr("Pause"));
  stop_button_->setEnabled(running);
  reset_button_->setEnabled(!running);
  execute_button_->setEnabled(final_grasp_available_ && !running && best_table_->currentRow() >= 0);
  execute_button_->setToolTip(final_grasp_available_ ? tr("Approach, close and measure ε and ν")
                                                     : tr(kNeedsFinalGrasp));
}

void PlannerDialog::setFinalGraspAvailable(bool available) {
  final_grasp_available_ = available;
  if (auto* model = qobject_cast<QStandardItemModel*>(energy_->model())) {
    // Q_final as a planner energy comes with the same final-grasp module as the seam.
    model->item(1)->setEnabled(available);
    model->item(1)->setToolTip(available ? tr("Plan on the final grasp's −(100ε + 30ν)")
                                         : tr(kNeedsFinalGrasp));
  }
  updateControls();
}

bool PlannerDialog::start() {
  if (runner_->running() || !problem_) return false;
  PlannerSettings s;
  try {
    s = settings();
  } catch (const Error& e) {
    status_->setText(QString::fromStdString(e.what()));
    return false;
  }
  // Another contact mode than the loaded problem's: the same problem rebuilt in it (its distance
  // field from the build cache, where loading put it).
  HandModel preset_hand;
  preset_hand.virtual_contacts = problem_->presetContacts();
  if (resolveContactMode(s.contacts, preset_hand) != problem_->contactMode()) {
    try {
      const BuildCache cache(BuildCache::defaultDirectory(), &std::cerr);
      problem_ = withContactMode(*problem_, s.contacts, &cache);
    } catch (const Error& e) {
      status_->setText(QString::fromStdString(e.what()));
      return false;
    }
  }
  result_.reset();
  best_table_->setRowCount(0);
  chart_->clear();
  clearProgress();
  limits_ = runLimits(s);
  if (!runner_->start(problem_, s)) return false;
  rememberSettings(s);
  status_->setText(tr("running"));
  updateControls();
  emit planStarted();
  return true;
}

void PlannerDialog::togglePause() {
  if (!runner_->running()) return;
  const bool pause = !runner_->paused();
  runner_->setPaused(pause);
  status_->setText(pause ? tr("paused (between generations)") : tr("running"));
  updateControls();
}

void PlannerDialog::stop() {
  if (!runner_->running()) return;
  status_->setText(tr("stopping…"));
  runner_->stop();
}

void PlannerDialog::reset() {
  if (runner_->running()) return;
  result_.reset();
  best_table_->setRowCount(0);
  chart_->clear();
  clearProgress();
  updateControls();
  emit resultsCleared();
}

void PlannerDialog::setResult(const PlanResult& result) {
  result_ = result;
  chart_->setCurves(result.curves);
  PlanSnapshot last;
  last.generation = result.generations;
  last.evaluations = result.evaluations;
  last.elapsed_s = result.seconds;
  const ProgressReadout r = readout(last);
  generation_->setText(r.counter);
  run_progress_->setValue(r.fraction >= 0 ? static_cast<int>(1000 * r.fraction) : 0);
  eta_->setText(QStringLiteral("—"));
  rate_->setText(r.rate.isEmpty() ? QStringLiteral("—") : r.rate);
  evaluations_done_->setText(groupedNumber(result.evaluations));
  best_energy_->setText(number(result.best.empty() ? std::numeric_limits<double>::infinity()
                                                   : result.best.front().energy));
  elapsed_->setText(tr("%1 s").arg(number(result.seconds, 3)));
  illegal_->setText(QString::number(result.illegal_repeats));
  fillBestTable();
  updateControls();
}

void PlannerDialog::onProgress(const PlanProgress& p) {
  const PlanSnapshot& s = p.snapshot;
  const ProgressReadout r = readout(s);
  generation_->setText(r.counter);
  // Unbounded runs (a stop button only) show a busy bar.
  if (r.fraction >= 0) {
    run_progress_->setRange(0, 1000);
    run_progress_->setValue(static_cast<int>(1000 * r.fraction));
  } else {
    run_progress_->setRange(0, 0);
  }
  eta_->setText(r.eta.isEmpty() ? QStringLiteral("—") : r.eta);
  rate_->setText(r.rate.isEmpty() ? QStringLiteral("—") : r.rate);
  evaluations_done_->setText(groupedNumber(s.evaluations));
  best_energy_->setText(number(s.best_energy));
  elapsed_->setText(tr("%1 s").arg(number(s.elapsed_s, 3)));
  illegal_->setText(QString::number(s.illegal_repeats));
  chart_->append(p.new_points);
  emit progressed(p);
}

void PlannerDialog::onFinished(const PlanResult& result) {
  // The runner's curves are authoritative; the live ones were rebuilt from snapshots.
  setResult(result);
  run_progress_->setRange(0, 1000);
  if (result.stop_reason != StopReason::StopRequested) run_progress_->setValue(1000);
  status_->setText(finishText(result));
  updateControls();
  emit planFinished(result);
}

void PlannerDialog::onFailed(const QString& message) {
  status_->setText(tr("failed: %1").arg(message));
  updateControls();
  emit planFailed(message);
}

void PlannerDialog::fillBestTable() {
  best_table_->setRowCount(0);
  if (!result_) return;
  // One column per search variable, named with its unit.
  std::vector<VariableColumn> columns;
  QStringList headers{tr("#"), tr("energy")};
  if (problem_)
    for (int i = 0; i < problem_->space().size(); ++i) {
      columns.push_back(variableColumn(i, problem_->space().range(i).name));
      headers << columns.back().header;
    }
  best_table_->setColumnCount(headers.size());
  best_table_->setHorizontalHeaderLabels(headers);
  best_table_->setRowCount(static_cast<int>(result_->best.size()));
  for (int row = 0; row < best_table_->rowCount(); ++row) {
    const ScoredState& b = result_->best[static_cast<std::size_t>(row)];
    best_table_->setItem(row, 0, new QTableWidgetItem(QString::number(row + 1)));
    best_table_->setItem(row, 1, new QTableWidgetItem(number(b.energy)));
    for (std::size_t i = 0; i < b.state.size() && i < columns.size(); ++i)
      best_table_->setItem(row, static_cast<int>(i) + 2,
                           new QTableWidgetItem(QLocale::c().toString(b.state[i] * columns[i].scale,
                                                                      'f', i < 6 ? 1 : 3)));
  }
  best_table_->resizeColumnsToContents();
}

void PlannerDialog::clearProgress() {
  for (QLabel* l :
       {generation_, evaluations_done_, best_energy_, elapsed_, illegal_, status_, eta_, rate_})
    l->setText(QStringLiteral("—"));
  run_progress_->setRange(0, 1000);
  run_progress_->setValue(0);
}

}  // namespace evograsp::ui
