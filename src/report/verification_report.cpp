#include "report/verification_report.hpp"

#include "kernel/check.hpp"

namespace dc::report {

kernel::OverallVerdict overall_verdict(const VerificationReport& report) {
  std::vector<const kernel::CheckedDerivation*> derivations;
  for (const auto& f : report.files) derivations.push_back(&f.derivation);
  return kernel::overall_verdict(derivations, report.comparisons, report.load_failures.size());
}

Tally tally(const VerificationReport& report) {
  Tally t;
  const auto count = [&t](const std::vector<kernel::ClaimResult>& claims) {
    for (const auto& c : claims) {
      ++t.claims;
      switch (c.verdict()) {
        case kernel::Verdict::proved:
          ++t.proved;
          break;
        case kernel::Verdict::refuted:
          ++t.refuted;
          break;
        case kernel::Verdict::unproved:
          ++t.unproved;
          break;
      }
    }
  };
  for (const auto& f : report.files) {
    ++t.derivations;
    count(f.derivation.setup());
    for (const auto& s : f.derivation.steps()) {
      ++t.steps;
      count(s.claims());
    }
  }
  t.files_not_loaded = report.load_failures.size();
  return t;
}

namespace {

std::string counted(std::size_t n, const std::string& singular, const std::string& plural) {
  return std::to_string(n) + " " + (n == 1 ? singular : plural);
}

}  // namespace

std::string summary_line(const VerificationReport& report) {
  const Tally t = tally(report);
  std::string line = "summary: " + counted(t.derivations, "derivation", "derivations") + ", " +
                     counted(t.steps, "step", "steps") + ", " +
                     counted(t.claims, "claim", "claims") + ": " + std::to_string(t.proved) +
                     " proved, " + std::to_string(t.refuted) + " refuted, " +
                     std::to_string(t.unproved) + " unproved";
  if (t.files_not_loaded > 0) {
    line += "; " + counted(t.files_not_loaded, "file", "files") + " not loaded";
  }
  return line;
}

}  // namespace dc::report
