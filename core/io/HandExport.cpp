#include "core/io/HandExport.h"

#include <random>
#include <system_error>

#include "core/Errors.h"
#include "core/io/EigenGraspWriter.h"
#include "core/io/GraspItWriter.h"
#include "core/io/HandExportModel.h"
#include "core/io/HandLoader.h"
#include "core/io/MeshWriter.h"
#include "core/io/VirtualContactWriter.h"

namespace evograsp::io {

namespace fs = std::filesystem;

namespace {

// A new folder beside `dir` for the files until they are complete.
fs::path stagingFolder(const fs::path& dir) {
  std::random_device seed;
  const fs::path parent = dir.parent_path().empty() ? fs::path(".") : dir.parent_path();
  std::error_code made;
  fs::create_directories(parent, made);
  for (int attempt = 0; attempt < 16; ++attempt) {
    const fs::path stage =
        parent / ("." + dir.filename().string() + ".partial-" + std::to_string(seed()));
    std::error_code error;
    if (fs::create_directory(stage, error)) return stage;
    if (error)
      throw Error(dir.string() + ": cannot create a folder beside it (" + error.message() + ")");
  }
  throw Error(dir.string() + ": cannot create a staging folder beside it");
}

void checkTarget(const fs::path& dir) {
  std::error_code error;
  if (!fs::exists(dir, error)) return;
  if (!fs::is_directory(dir, error) || !fs::is_empty(dir, error))
    throw Error(dir.string() + ": exists and is not an empty folder; export-hand writes a new one");
}

// Writes the meshes, the sidecar and its files; returns the main file's name.
fs::path writeRobotFiles(const HandModel& hand, HandFormat format, const fs::path& stage,
                         std::vector<std::string>& warnings) {
  ExportModel model = exportModel(hand);
  warnings.insert(warnings.end(), model.warnings.begin(), model.warnings.end());
  fs::create_directory(stage / "meshes");
  for (std::size_t f = 0; f < model.frames.size(); ++f)
    if (!meshFileOf(model, f).empty())
      writeBinaryStl(stage / meshFileOf(model, f), model.meshes[f]);
  if (!model.sidecar.eigengrasps.empty())
    writeTextFile(stage / model.sidecar.eigengrasps, eigenGraspsXml(hand.eigengrasps));
  if (!model.virtual_contacts.empty())
    writeTextFile(stage / model.sidecar.virtual_contacts,
                  virtualContactsXml(hand, model.virtual_contacts));
  const bool urdf = format == HandFormat::Urdf;
  const fs::path main = fileStem(model.name) + (urdf ? ".urdf" : ".xml");
  writeTextFile(stage / main, urdf ? urdfText(model) : mjcfText(model));
  if (!urdf) model.sidecar.disabled_collisions.clear();  // the MJCF's <contact> has them
  fs::path sidecar = main;
  sidecar.replace_extension(".evograsp.json");
  writeTextFile(stage / sidecar, handSidecarJson(model.sidecar));
  return main;
}

}  // namespace

HandFormat parseHandFormat(const std::string& name) {
  if (name == "urdf") return HandFormat::Urdf;
  if (name == "mjcf") return HandFormat::Mjcf;
  if (name == "graspit") return HandFormat::GraspIt;
  throw InvalidArgument("unknown hand format '" + name + "' (expected urdf, mjcf or graspit)");
}

std::string meshFileOf(const ExportModel& model, std::size_t f) {
  if (model.frames[f].link < 0 || model.meshes[f].empty()) return "";
  return "meshes/" + model.frames[f].name + ".stl";
}

HandExportResult exportHand(const HandModel& hand, HandFormat format, const fs::path& dir) {
  checkTarget(dir);
  HandExportResult result;
  const fs::path stage = stagingFolder(dir);
  try {
    const fs::path main = format == HandFormat::GraspIt
                              ? writeGraspItFiles(hand, stage)
                              : writeRobotFiles(hand, format, stage, result.warnings);
    try {
      loadHand(stage / main);  // what was written must load
    } catch (const LoadError& e) {
      throw Error(dir.string() + ": the exported hand does not load back: " + e.message() +
                  (e.element().empty() ? "" : " (<" + e.element() + ">)"));
    }
    std::error_code error;
    if (fs::exists(dir)) fs::remove(dir, error);
    fs::rename(stage, dir, error);
    if (error)
      throw Error(dir.string() + ": cannot move the export into place (" + error.message() + ")");
    result.file = dir / main;
  } catch (...) {
    std::error_code ignored;
    fs::remove_all(stage, ignored);
    throw;
  }
  return result;
}

}  // namespace evograsp::io
