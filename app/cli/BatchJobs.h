#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "app/cli/ComparePairs.h"
#include "core/io/ObjectLoader.h"

namespace evograsp::cli {

// The objects `--objects` names: every loadable model or mesh file in a folder (not its
// subfolders), or the lines of a list file (paths relative to it, built-in names, '#' comments).
// Sorted by path for a folder, in order for a list. Throws Error for a missing folder or list
// and for one that names nothing.
std::vector<std::filesystem::path> batchObjects(const std::string& spec,
                                                const io::ResourceLocator& resources);

// "--shard i/N": a job belongs to shard (its key as a number) mod N, so the same job, whatever
// its place in the list, is always in the same shard. Throws UsageError for i >= N, N = 0 or
// syntax.
struct Shard {
  std::size_t index = 0, count = 1;
  bool owns(const std::string& job_key) const;
};
Shard parseShard(const std::string& text);

// A model as batch identifies it: its content hash, or why it did not load.
struct BatchModel {
  std::string name;
  std::filesystem::path file;
  std::string hash;   // empty when it did not load
  std::string error;  // why not
};
BatchModel identifyHand(const std::filesystem::path& file);
BatchModel identifyObject(const std::filesystem::path& file, const io::ObjectLoadOptions& options);

// One (hand, object, seed) of the batch. Its key is the same for the same hand and object
// contents, planner, parameters and seed, wherever the files are.
struct BatchJob {
  std::size_t hand = 0, object = 0, pair = 0;
  std::uint64_t seed = 0;
  std::string key;
};
// Hands first, then objects, then seeds: the jobs of one pair come together.
std::vector<BatchJob> batchJobs(const std::vector<BatchModel>& hands,
                                const std::vector<BatchModel>& objects,
                                const std::vector<std::uint64_t>& seeds, const std::string& planner,
                                const std::string& parameters);

}  // namespace evograsp::cli
