#include <iostream>

#include "app/cli/Commands.h"
#include "app/cli/ProblemArgs.h"
#include "core/Errors.h"
#include "core/io/HandExport.h"
#include "core/io/ResourceLocator.h"

namespace evograsp::cli {

nlohmann::json runExportHand(const CommandLine& args) {
  args.accept(withHandFileOptions({"hand", "format", "out"}));
  const std::string format_name = args.required("format");
  io::HandFormat format;
  try {
    format = io::parseHandFormat(format_name);
  } catch (const InvalidArgument& e) {
    throw UsageError{std::string("--format: ") + e.what()};
  }
  const std::string out = args.required("out");
  const HandModel hand = loadHandArg(args, io::ResourceLocator::fromEnvironment());
  const io::HandExportResult result = io::exportHand(hand, format, out);
  for (const std::string& w : result.warnings) std::cerr << "warning: " << w << "\n";
  std::cerr << "wrote " << hand.name << " as " << format_name << " to " << result.file.string()
            << "\n";
  return {{"file", result.file.string()},
          {"format", format_name},
          {"hand", hand.name},
          {"warnings", result.warnings}};
}

}  // namespace evograsp::cli
