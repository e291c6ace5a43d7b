// Fuzz target: `derivcheck verify` on one file, in memory: load, check with a
// small work budget, compare the methods, and write every output format and
// the report's documents. Bad mathematics must come out as verdicts, never
// as an exception.

#include <cstddef>
#include <cstdint>
#include <memory>
#include <sstream>
#include <string>

#include "derivation/loader.hpp"
#include "fuzz_support.hpp"
#include "kernel/check.hpp"
#include "report/github_writer.hpp"
#include "report/json_writer.hpp"
#include "report/junit_writer.hpp"
#include "report/report_files.hpp"
#include "report/sarif_writer.hpp"
#include "report/text_writer.hpp"
#include "report/verification_report.hpp"
#include "trig/internal_error.hpp"

namespace {

using namespace dc;

void write_every_format(const report::VerificationReport& checked) {
  std::ostringstream out;
  report::write_text(out, checked, report::TextOptions{true});
  report::write_json(out, checked);
  report::write_junit(out, checked);
  report::write_sarif(out, checked);
  report::write_github(out, checked);
  (void)report::generate_report(checked);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::shared_ptr<const derivation::Derivation> model;
  try {
    model = std::make_shared<const derivation::Derivation>(
        derivation::load_text(fuzz::as_text(data, size), "fuzz.toml"));
  } catch (const derivation::LoadError&) {
    return 0;
  }
  kernel::CheckOptions options;
  options.work_units = fuzz::fuzz_work_units;
  try {
    report::VerificationReport checked;
    checked.tool_version = "fuzz";
    checked.files.push_back({"fuzz.toml", kernel::check(model, options)});
    checked.comparisons = kernel::compare_methods({&checked.files.front().derivation}, options);
    write_every_format(checked);
  } catch (const trig::InternalError& e) {
    fuzz::finding("internal error", e.what());
  } catch (const std::exception& e) {
    fuzz::finding("an exception escaped the pipeline", e.what());
  }
  return 0;
}
