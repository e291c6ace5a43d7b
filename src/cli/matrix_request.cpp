#include "cli/matrix_request.hpp"

#include <algorithm>
#include <cstddef>
#include <stdexcept>

#include "derivation/matrix_table.hpp"
#include "methods/conventions.hpp"
#include "report/matrix_code.hpp"

namespace dc::cli {
namespace {

using report::shown_sequence;

[[noreturn]] void usage(const std::string& message) { throw std::invalid_argument(message); }

std::string checked_angle_name(const std::string& name, std::size_t index) {
  if (name.empty()) usage("angle " + std::to_string(index + 1) + " in --angles is empty");
  return derivation::expression_angle_name(name);
}

std::vector<std::string> angle_names(const MatrixSettings& settings, std::size_t rotations) {
  if (settings.angles.empty()) return methods::default_angle_names(rotations);
  std::vector<std::string> names;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = settings.angles.find(',', start);
    names.push_back(settings.angles.substr(start, comma - start));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  if (names.size() != rotations) {
    usage("--angles gives " + std::to_string(names.size()) + " angle" +
          (names.size() == 1 ? "" : "s") + " for " + std::to_string(rotations) + " rotation" +
          (rotations == 1 ? "" : "s") + " in '" + shown_sequence(settings.sequence) +
          "'; give one name per letter");
  }
  for (std::size_t i = 0; i < names.size(); ++i) names[i] = checked_angle_name(names[i], i);
  return names;
}

}  // namespace

MatrixRequest checked_request(const MatrixSettings& settings) {
  MatrixRequest request;
  try {
    request.axes = methods::parse_sequence(settings.sequence);
  } catch (const std::invalid_argument& e) {
    usage(std::string("invalid rotation sequence '") + shown_sequence(settings.sequence) +
          "': " + e.what());
  }
  const std::vector<std::string> names = angle_names(settings, request.axes.size());
  request.subject = {settings.sequence, settings.extrinsic, settings.active, names};
  const std::string sequence = shown_sequence(settings.sequence);
  if (settings.method == "modular" && settings.prove.empty()) {
    usage("--method modular tests a claim and does not compute the matrix; add --prove orthogonal");
  }
  const bool code_format = report::is_code_format(settings.format);
  if (code_format && !settings.prove.empty()) {
    usage("--prove prints verdicts; use it with --format text or json");
  }
  const bool derived = !settings.derivative.empty() || settings.small_angle || settings.inverse;
  if (derived && !settings.prove.empty()) {
    usage(
        "--prove orthogonal is about R itself; use it without --derivative, --small-angle and "
        "--inverse (each of them decides its own check)");
  }
  const std::vector<std::string> distinct = report::distinct_names(names);
  if (!settings.derivative.empty()) {
    request.derivative = checked_angle_name(settings.derivative, 0);
    if (std::find(names.begin(), names.end(), request.derivative) == names.end()) {
      usage("--derivative " + settings.derivative + ": not an angle of '" + sequence +
            "' (its angles: " + report::join_names(distinct, ", ") + ")");
    }
  }
  if (settings.inverse) {
    if (methods::sequence_kind(request.axes) == methods::SequenceKind::other) {
      usage(
          "--inverse needs three rotations with consecutive axes distinct: a "
          "Tait-Bryan sequence such as xyz or a proper Euler sequence such as zxz, "
          "not '" +
          sequence + "'");
    }
    if (distinct.size() != 3) {
      usage("--inverse needs three different angles, not " + report::join_names(names, ", "));
    }
    if (code_format) {
      usage(
          "--inverse prints formulas in asin and atan2 as text; use it with "
          "--format text or json");
    }
  }
  const std::string function =
      report::code_target(request.derivative, settings.small_angle).function;
  if (auto problem = report::parameter_name_problem(distinct, settings.format, function)) {
    usage(*problem);
  }
  return request;
}

}  // namespace dc::cli
