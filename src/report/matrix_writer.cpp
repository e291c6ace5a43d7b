#include "report/matrix_writer.hpp"

#include <cstddef>
#include <utility>

#include <nlohmann/json.hpp>

#include "report/matrix_claims_output.hpp"
#include "report/matrix_code.hpp"
#include "trig/verdict.hpp"

namespace dc::report {
namespace {

using Json = nlohmann::ordered_json;  // keys in the order of the contract

MatrixEntries text_entries(const methods::Matrix3& m, const expr::SymbolTable& symbols) {
  return print_matrix_entries(m, symbols, expr::Syntax::text);
}

void write_text_header(std::ostream& out, const MatrixSubject& subject) {
  out << describe_matrix(subject) << '\n' << "angles: " << join_names(subject.angles, ", ") << '\n';
}

constexpr const char* first_order_note =
    "exact to first order; the neglected terms are of second order in the angles";

constexpr const char* holds_word = "HOLDS WITH HIGH PROBABILITY";
constexpr const char* refuted_word = "REFUTED";

std::string modular_claim_text(const methods::ModularClaim& c, std::size_t prime_bits) {
  if (c.outcome == methods::ModularOutcome::refuted) {
    return c.statement + ": " + refuted_word + " (" + c.detail +
           "; a nonzero value mod p is an exact refutation)";
  }
  return c.statement + ": " + holds_word + " (modular identity test at " +
         std::to_string(c.points_tested) + " points mod a random " + std::to_string(prime_bits) +
         "-bit prime; a false identity passes with probability < 2^-" +
         std::to_string(c.probability_exponent) + ")";
}

}  // namespace

void write_matrix(std::ostream& out, const MatrixOutput& o, const methods::Matrix3& r,
                  const methods::MatrixClaims* proof) {
  if (o.format == "json") {
    Json j = matrix_json_header(o.subject);
    j["matrix"] = matrix_json(text_entries(r, o.symbols));
    if (proof) j["proof"] = claims_json(*proof, "orthogonal");
    out << j.dump(2) << '\n';
  } else if (is_code_format(o.format)) {
    write_matrix_code(out, o.subject, o.format, code_target("", false), r, o.symbols);
  } else {
    write_text_header(out, o.subject);
    write_text_entries(out, text_entries(r, o.symbols));
    if (proof) {
      write_claims_text(
          out, *proof,
          {"orthogonality, decided exactly by the trig normal form:", "R*R^T = I and det(R) = 1"});
    }
  }
}

void write_matrix_not_computed(std::ostream& out, const MatrixSubject& subject,
                               const std::string& format, const std::string& reason) {
  if (format == "json") {
    Json j = matrix_json_header(subject);
    j["matrix"] = nullptr;
    j["proof"] = {{"claim", "orthogonal"},
                  {"method", "normal-form"},
                  {"verdict", trig::to_string(trig::Verdict::unproved)},
                  {"reason", reason},
                  {"claims", Json::array()}};
    out << j.dump(2) << '\n';
  } else {
    out << describe_matrix(subject) << '\n'
        << "summary: R*R^T = I and det(R) = 1: " << trig::to_string(trig::Verdict::unproved) << " ("
        << reason << ")\n"
        << "hint: the work budget ran out; " << matrix_budget_hint << '\n';
  }
}

void write_derivative(std::ostream& out, const MatrixOutput& o, const std::string& angle,
                      const methods::Matrix3& d, const methods::MatrixClaims& check) {
  const std::string identity = "dR*R^T + R*dR^T = 0";
  if (is_code_format(o.format)) {
    write_matrix_code(out, o.subject, o.format, code_target(angle, false), d, o.symbols);
  } else if (o.format == "json") {
    Json j = matrix_json_header(o.subject);
    j["derivative"] = {{"angle", angle},
                       {"matrix", matrix_json(text_entries(d, o.symbols))},
                       {"check", claims_json(check, identity)}};
    out << j.dump(2) << '\n';
  } else {
    write_text_header(out, o.subject);
    out << "derivative with respect to " << angle
        << " (each entry differentiated, then simplified by the trig normal form):\n";
    const MatrixEntries e = text_entries(d, o.symbols);
    for (std::size_t i = 0; i < 3; ++i) {
      for (std::size_t j = 0; j < 3; ++j) {
        out << "da" << (i + 1) << (j + 1) << "/d" << angle << " = " << e[i][j] << '\n';
      }
    }
    // R*R^T = I for every angle, so its derivative vanishes: a check of dR
    // that fails if any entry of it is wrong.
    write_claims_text(out, check,
                      {"check: d(R*R^T)/d" + angle +
                           " = dR*R^T + R*dR^T = 0, since R*R^T = I "
                           "for every " +
                           angle + "; decided exactly by the trig normal form:",
                       identity, "raise the work budget with --max-work"});
  }
}

void write_small_angle(std::ostream& out, const MatrixOutput& o, const methods::Matrix3& r1,
                       const methods::MatrixClaims& check) {
  if (is_code_format(o.format)) {
    write_matrix_code(out, o.subject, o.format, code_target("", true), r1, o.symbols);
    return;
  }
  if (o.format == "json") {
    Json j = matrix_json_header(o.subject);
    j["small_angle"] = {{"matrix", matrix_json(text_entries(r1, o.symbols))},
                        {"order", first_order_note},
                        {"check", claims_json(check, "first-order")}};
    out << j.dump(2) << '\n';
    return;
  }
  write_text_header(out, o.subject);
  out << "first-order matrix R1 for small angles (sin a -> a, cos a -> 1, products of two or more "
         "angles dropped): "
      << first_order_note << '\n';
  write_text_entries(out, text_entries(r1, o.symbols));
  out << "\ncheck: R1 and R agree at zero angles, and so do their first derivatives; decided "
         "exactly by the trig normal form:\n";
  // One line per group (the entries of one identity), and the entries of a
  // group that is not proved.
  for (const auto& g : check.groups()) {
    out << g.statement() << ": " << trig::to_string(g.verdict()) << " (" << g.claims().size()
        << " entries)\n";
    for (const auto& c : g.claims()) {
      if (c.verdict() != trig::Verdict::proved) out << "  " << claim_line(c, c.statement()) << '\n';
    }
  }
  write_claims_summary(out, check,
                       {"", "R1 - R vanishes to first order at zero angles",
                        "raise the work budget with --max-work"});
  out << "the rest, R - R1, is then of second order in the angles by Taylor's theorem (not a "
         "claim the kernel decides); R1 is not orthogonal: R1*R1^T = I only to first order\n";
}

void write_modular(std::ostream& out, const MatrixSubject& subject, const std::string& format,
                   const methods::ModularOrthogonality& result, std::uint64_t seed) {
  const bool holds = result.all_hold();
  if (format == "json") {
    Json claims = Json::array();
    for (const auto& c : result.claims) {
      Json claim;
      claim["statement"] = c.statement;
      claim["verdict"] = c.outcome == methods::ModularOutcome::refuted ? refuted_word : holds_word;
      claim["points"] = c.points_tested;
      if (c.outcome == methods::ModularOutcome::refuted) {
        claim["detail"] = c.detail;
      } else {
        claim["false_pass_probability_below"] = "2^-" + std::to_string(c.probability_exponent);
      }
      claims.push_back(std::move(claim));
    }
    Json j = matrix_json_header(subject);
    j["proof"] = {{"claim", "orthogonal"},
                  {"method", "modular"},
                  {"verdict", holds ? holds_word : refuted_word},
                  {"prime_bits", result.prime_bits},
                  {"seed", seed},
                  {"note",
                   "randomized identity test with exact arithmetic, not a proof; the "
                   "matrix itself is not computed"},
                  {"claims", std::move(claims)}};
    out << j.dump(2) << '\n';
    return;
  }
  out << describe_matrix(subject) << '\n'
      << "method: modular identity test (exact arithmetic mod a random prime at random points; "
         "randomized, not a proof); the matrix itself is not computed or printed\n";
  for (const auto& c : result.claims) out << modular_claim_text(c, result.prime_bits) << '\n';
  if (holds) {
    out << "summary: R*R^T = I and det(R) = 1: " << holds_word
        << " (not a proof; --method normal-form decides exactly)\n";
  } else {
    out << "summary: R*R^T = I and det(R) = 1: " << refuted_word << '\n';
  }
}

}  // namespace dc::report
