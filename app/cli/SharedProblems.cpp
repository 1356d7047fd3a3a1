#include "app/cli/SharedProblems.h"

#include "app/cli/PlanArgs.h"

namespace evograsp::cli {

SharedProblems::SharedProblems(std::vector<ModelPair> pairs, io::ObjectLoadOptions options,
                               std::optional<std::string> ranges,
                               const std::vector<int>& runs_per_pair, const BuildCache* cache,
                               std::optional<ContactMode> contacts)
    : pairs_(std::move(pairs)),
      options_(std::move(options)),
      ranges_(std::move(ranges)),
      cache_(cache),
      contacts_(contacts) {
  for (std::size_t i = 0; i < pairs_.size(); ++i) {
    slots_.push_back(std::make_unique<Slot>());
    slots_.back()->remaining = i < runs_per_pair.size() ? runs_per_pair[i] : 0;
  }
}

std::shared_ptr<const SharedProblems::Loaded> SharedProblems::load(const ModelPair& pair) const {
  auto loaded = std::make_shared<Loaded>();
  try {
    auto problem = loadPairProblem(pair, options_, cache_, contacts_);
    SearchSpace space = problem->space();
    if (ranges_) applyRanges(*ranges_, space);
    loaded->space = std::move(space);
    loaded->problem = std::move(problem);
  } catch (const std::exception& e) {
    loaded->error = e.what();
  } catch (const UsageError& e) {  // a --range naming a variable this hand lacks
    loaded->error = e.message;
  }
  if (!loaded->error.empty()) loaded->problem.reset();
  return loaded;
}

std::shared_ptr<const SharedProblems::Loaded> SharedProblems::acquire(std::size_t pair) {
  Slot& slot = *slots_.at(pair);
  // Runs of other pairs load theirs meanwhile; those of this pair wait for this one load.
  const std::lock_guard<std::mutex> lock(slot.mutex);
  if (!slot.loaded) {
    slot.value = load(pairs_[pair]);
    slot.loaded = true;
  }
  return slot.value;
}

void SharedProblems::release(std::size_t pair) {
  Slot& slot = *slots_.at(pair);
  const std::lock_guard<std::mutex> lock(slot.mutex);
  if (--slot.remaining <= 0) slot.value.reset();
}

}  // namespace evograsp::cli
