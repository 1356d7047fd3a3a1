#pragma once

#include <QObject>
#include <QString>
#include <functional>
#include <memory>
#include <thread>

#include "core/evaluation/GraspProblem.h"

namespace evograsp::ui {

// What to load: built-in names or files, and the problem now shown, whose hand or object is
// copied instead of read again when its spec is unchanged.
struct ProblemRequest {
  QString hand_spec, object_spec;
  std::shared_ptr<const GraspProblem> current;
  QString current_hand, current_object;
};

// Reads the models and builds the problem (distance field from the build cache in
// ~/.cache/evograsp when it holds it). `progress` hears each stage. Throws on bad input.
std::shared_ptr<const GraspProblem> loadProblem(const ProblemRequest& request,
                                                const std::function<void(QString)>& progress = {});

// Loads a problem on a worker thread so the window stays responsive. The result reaches the
// GUI thread through queued signals (the loader lives there, its signals are emitted from the
// worker); the problem is immutable, so handing it over is safe. One load at a time; the
// destructor waits for a running one.
class ProblemLoader final : public QObject {
  Q_OBJECT

 public:
  explicit ProblemLoader(QObject* parent = nullptr);
  ~ProblemLoader() override;

  bool busy() const { return busy_; }
  // False (and nothing started) while another load runs.
  bool start(ProblemRequest request);

 signals:
  void progress(const QString& stage);
  void loaded(std::shared_ptr<const evograsp::GraspProblem> problem, const QString& hand_spec,
              const QString& object_spec);
  void failed(const QString& message);

 private:
  void onDone();

  std::thread worker_;
  bool busy_ = false;  // GUI thread only
};

}  // namespace evograsp::ui

Q_DECLARE_METATYPE(std::shared_ptr<const evograsp::GraspProblem>)
