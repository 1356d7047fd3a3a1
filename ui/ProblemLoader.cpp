#include "ui/ProblemLoader.h"

#include <QMetaType>
#include <iostream>

#include "core/cache/BuildCache.h"
#include "core/io/HandLoader.h"
#include "core/io/ObjectLoader.h"
#include "core/io/ResourceLocator.h"

namespace evograsp::ui {

std::shared_ptr<const GraspProblem> loadProblem(const ProblemRequest& r,
                                                const std::function<void(QString)>& progress) {
  const auto stage = [&](const QString& text) {
    if (progress) progress(text);
  };
  const auto resources = io::ResourceLocator::fromEnvironment();
  const bool same_hand = r.current && r.hand_spec == r.current_hand;
  const bool same_object = r.current && r.object_spec == r.current_object;
  if (!same_hand) stage(QObject::tr("Reading the hand %1…").arg(r.hand_spec));
  HandModel hand =
      same_hand ? r.current->hand() : io::loadHand(resources.hand(r.hand_spec.toStdString()));
  if (!same_object) stage(QObject::tr("Reading the object %1…").arg(r.object_spec));
  ObjectModel object = same_object ? r.current->object()
                                   : io::loadObject(resources.object(r.object_spec.toStdString()));
  stage(QObject::tr("Building collision and distance data for %1 + %2…")
            .arg(QString::fromStdString(hand.name), QString::fromStdString(object.name)));
  const BuildCache cache(BuildCache::defaultDirectory(), &std::cerr);
  GraspProblemOptions options;
  options.cache = &cache;
  return std::make_shared<const GraspProblem>(std::move(hand), std::move(object), options);
}

ProblemLoader::ProblemLoader(QObject* parent) : QObject(parent) {
  qRegisterMetaType<std::shared_ptr<const GraspProblem>>();
  // Queued even when emitted on the GUI thread, so `busy_` is cleared after the receivers ran.
  connect(this, &ProblemLoader::loaded, this, &ProblemLoader::onDone, Qt::QueuedConnection);
  connect(this, &ProblemLoader::failed, this, &ProblemLoader::onDone, Qt::QueuedConnection);
}

ProblemLoader::~ProblemLoader() {
  if (worker_.joinable()) worker_.join();
}

bool ProblemLoader::start(ProblemRequest request) {
  if (busy_) return false;
  if (worker_.joinable()) worker_.join();  // finished: onDone ran
  busy_ = true;
  worker_ = std::thread([this, request = std::move(request)] {
    try {
      auto problem = loadProblem(request, [this](const QString& s) { emit progress(s); });
      emit loaded(std::move(problem), request.hand_spec, request.object_spec);
    } catch (const std::exception& e) {
      emit failed(QString::fromStdString(e.what()));
    }
  });
  return true;
}

void ProblemLoader::onDone() {
  busy_ = false;
}

}  // namespace evograsp::ui
