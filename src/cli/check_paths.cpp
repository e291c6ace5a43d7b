#include "cli/check_paths.hpp"

#include <memory>
#include <ostream>
#include <utility>

#include "derivation/loader.hpp"
#include "kernel/check.hpp"
#include "report/text_writer.hpp"

namespace dc::cli {
namespace {

struct LoadedFile {
  std::string path;  ///< as given, or as derivation_files returned it
  std::shared_ptr<const derivation::Derivation> model;
};

// Loads the files one by one, so that one bad file does not hide the others;
// its error lines go to `err` as they come, and it is left out of the report.
std::vector<LoadedFile> load_all(const std::vector<std::string>& paths, const LimitOptions& o,
                                 report::VerificationReport& report, std::ostream& err) {
  derivation::LoadLimits limits;
  limits.expressions = o.limits;
  limits.max_file_bytes = o.max_file_bytes;
  const auto failed = [&](const std::string& path, std::vector<diag::Diagnostic> diagnostics) {
    report::write_diagnostics(err, diagnostics);
    report.load_failures.push_back({path, std::move(diagnostics)});
  };
  std::vector<LoadedFile> models;
  for (const auto& path : paths) {
    std::vector<std::string> files;
    try {
      files = derivation::derivation_files(path);
    } catch (const derivation::LoadError& e) {
      failed(path, e.diagnostics());
      continue;
    }
    // An empty directory would otherwise pass CI with nothing checked.
    if (files.empty())
      failed(path, {diag::error(path, {1, 1}, "no derivation files (*.toml) here")});
    for (const auto& file : files) {
      try {
        models.push_back({file, std::make_shared<const derivation::Derivation>(
                                    derivation::load_file(file, limits))});
      } catch (const derivation::LoadError& e) {
        failed(file, e.diagnostics());
      }
    }
  }
  return models;
}

}  // namespace

report::VerificationReport check_paths(std::vector<std::string> paths, const LimitOptions& limits,
                                       std::ostream& err) {
  if (paths.empty()) paths.emplace_back("derivations/");
  report::VerificationReport report;
  report.tool_version = DERIVCHECK_VERSION;
  const kernel::CheckOptions options = check_options(limits);
  for (const auto& [path, model] : load_all(paths, limits, report, err)) {
    report.files.push_back({path, kernel::check(model, options)});
  }
  std::vector<const kernel::CheckedDerivation*> checked;
  for (const auto& f : report.files) checked.push_back(&f.derivation);
  report.comparisons = kernel::compare_methods(checked, options);
  return report;
}

}  // namespace dc::cli
