#pragma once
// What each machine-readable writer prints for a verification report, as a
// string, for the tests of the writers.

#include <sstream>
#include <string>

#include "report/github_writer.hpp"
#include "report/json_writer.hpp"
#include "report/junit_writer.hpp"
#include "report/sarif_writer.hpp"
#include "report/verification_report.hpp"

namespace dc::test {

template <typename Writer>
std::string written(Writer write, const report::VerificationReport& r) {
  std::ostringstream out;
  write(out, r);
  return out.str();
}

inline std::string json_of(const report::VerificationReport& r) {
  return written(
      [](std::ostream& o, const report::VerificationReport& v) { report::write_json(o, v); }, r);
}
inline std::string junit_of(const report::VerificationReport& r) {
  return written(
      [](std::ostream& o, const report::VerificationReport& v) { report::write_junit(o, v); }, r);
}
inline std::string sarif_of(const report::VerificationReport& r) {
  return written(
      [](std::ostream& o, const report::VerificationReport& v) { report::write_sarif(o, v); }, r);
}
inline std::string github_of(const report::VerificationReport& r) {
  return written(
      [](std::ostream& o, const report::VerificationReport& v) { report::write_github(o, v); }, r);
}

}  // namespace dc::test
