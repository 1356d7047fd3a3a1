#include "app/cli/BatchJobs.h"

#include <algorithm>
#include <fstream>
#include <set>

#include "app/cli/CommandLine.h"
#include "core/Errors.h"
#include "core/cache/ContentHash.h"
#include "core/io/HandLoader.h"
#include "core/io/ResourceLocator.h"
#include "core/store/ModelIdentity.h"

namespace evograsp::cli {

namespace fs = std::filesystem;

namespace {

// What loadObject reads: GraspIt! bodies and the mesh formats.
const std::set<std::string> kObjectExtensions = {".xml", ".off", ".ply", ".stl",  ".obj",
                                                 ".iv",  ".wrl", ".dae", ".gltf", ".glb"};

std::string lowerExtension(const fs::path& p) {
  std::string e = p.extension().string();
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return std::tolower(c); });
  return e;
}

std::vector<fs::path> listedObjects(const fs::path& list, const io::ResourceLocator& resources) {
  std::ifstream in(list);
  if (!in) throw Error(list.string() + ": cannot read the object list");
  std::vector<fs::path> out;
  std::string line;
  while (std::getline(in, line)) {
    const auto begin = line.find_first_not_of(" \t\r");
    if (begin == std::string::npos || line[begin] == '#') continue;
    const std::string item = line.substr(begin, line.find_last_not_of(" \t\r") - begin + 1);
    const fs::path relative = list.parent_path() / item;
    if (fs::path(item).is_absolute() || fs::exists(relative)) {
      out.push_back(fs::path(item).is_absolute() ? fs::path(item) : relative);
      continue;
    }
    // A built-in name; anything else stays as written, a job that fails with the loader's error.
    try {
      out.push_back(resources.object(item));
    } catch (const std::exception&) {
      out.push_back(relative);
    }
  }
  return out;
}

}  // namespace

std::vector<fs::path> batchObjects(const std::string& spec, const io::ResourceLocator& resources) {
  const fs::path p(spec);
  std::vector<fs::path> out;
  if (fs::is_directory(p)) {
    for (const auto& entry : fs::directory_iterator(p))
      if (entry.is_regular_file() && kObjectExtensions.count(lowerExtension(entry.path())))
        out.push_back(entry.path());
    std::sort(out.begin(), out.end());
  } else if (fs::is_regular_file(p)) {
    out = listedObjects(p, resources);
  } else {
    throw Error(spec + ": no such folder or object list (--objects)");
  }
  if (out.empty())
    throw Error(spec + (fs::is_directory(p) ? ": no object or mesh files in the folder"
                                            : ": the object list names no object"));
  return out;
}

Shard parseShard(const std::string& text) {
  const auto slash = text.find('/');
  const auto number = [&text](const std::string& s) {
    if (s.empty() || s.find_first_not_of("0123456789") != std::string::npos || s.size() > 9)
      throw UsageError{"--shard takes i/N (0 <= i < N), got '" + text + "'"};
    return static_cast<std::size_t>(std::stoul(s));
  };
  if (slash == std::string::npos)
    throw UsageError{"--shard takes i/N (0 <= i < N), got '" + text + "'"};
  Shard s{number(text.substr(0, slash)), number(text.substr(slash + 1))};
  if (s.count == 0) throw UsageError{"--shard " + text + ": N must be at least 1"};
  if (s.index >= s.count) throw UsageError{"--shard " + text + ": i must be less than N"};
  return s;
}

bool Shard::owns(const std::string& job_key) const {
  return std::stoull(job_key.substr(0, 15), nullptr, 16) % count == index;
}

BatchModel identifyHand(const fs::path& file) {
  BatchModel m{file.stem().string(), file, "", ""};
  try {
    const HandModel hand = io::loadHand(file);
    m.name = hand.name;
    m.hash = store::handContentHash(hand);
  } catch (const std::exception& e) {
    m.error = e.what();
  }
  return m;
}

BatchModel identifyObject(const fs::path& file, const io::ObjectLoadOptions& options) {
  BatchModel m{file.stem().string(), file, "", ""};
  try {
    const ObjectModel object = io::loadObject(file, options);
    m.name = object.name;
    m.hash = store::objectContentHash(object);
  } catch (const std::exception& e) {
    m.error = e.what();
  }
  return m;
}

std::vector<BatchJob> batchJobs(const std::vector<BatchModel>& hands,
                                const std::vector<BatchModel>& objects,
                                const std::vector<std::uint64_t>& seeds, const std::string& planner,
                                const std::string& parameters) {
  std::vector<BatchJob> jobs;
  for (std::size_t h = 0; h < hands.size(); ++h)
    for (std::size_t o = 0; o < objects.size(); ++o)
      for (const std::uint64_t seed : seeds) {
        ContentHash key;
        key.text("evograsp batch job 1");
        // A model that does not load is known by its path until it does.
        key.text(hands[h].hash.empty() ? "file " + hands[h].file.string() : hands[h].hash);
        key.text(objects[o].hash.empty() ? "file " + objects[o].file.string() : objects[o].hash);
        key.text(planner);
        key.text(parameters);
        key.value(seed);
        jobs.push_back({h, o, h * objects.size() + o, seed, key.digest().hex()});
      }
  return jobs;
}

}  // namespace evograsp::cli
