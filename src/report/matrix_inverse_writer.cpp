#include "report/matrix_inverse_writer.hpp"

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "expr/printer.hpp"
#include "methods/questions.hpp"
#include "report/matrix_claims_output.hpp"
#include "trig/verdict.hpp"

namespace dc::report {
namespace {

using Json = nlohmann::ordered_json;

// "a31 = sin(phi)", "phi = 90deg: a12 = sin(omega + kappa)".
std::string structure_statement(const methods::MatrixClaim& c, const expr::SymbolTable& symbols,
                                const std::string& prefix) {
  return prefix + c.statement() + " = " + expr::print(c.rhs(), symbols);
}

// "R unchanged by omega -> omega + t, kappa -> kappa - t": only omega + kappa counts.
std::string invariance_text(const methods::InverseFormulas& f, const methods::GimbalCase& g) {
  return "R unchanged by " + f.names[0] + " -> " + f.names[0] + " + t, " + f.names[2] + " -> " +
         f.names[2] + (g.sign_of_last > 0 ? " - t" : " + t");
}

}  // namespace

void write_inverse(std::ostream& out, const MatrixOutput& o, const methods::InverseFormulas& f) {
  const bool tait_bryan = f.kind == methods::SequenceKind::tait_bryan;
  const std::string& middle = f.names[1];
  const std::string factor = (tait_bryan ? "cos(" : "sin(") + middle + ")";
  const std::string domain = methods::middle_domain(f) + " (where " + factor + " > 0); " +
                             f.names[0] + " and " + f.names[2] + " come out in (-180deg, 180deg]";
  const std::string lock = factor + " = 0";
  const auto structure = [&](const methods::MatrixClaim& c) {
    return structure_statement(c, o.symbols, "");
  };

  if (o.format == "json") {
    Json formulas = Json::array();
    for (const auto& r : f.recovery) {
      formulas.push_back({{"angle", f.names[r.rotation]}, {"formula", methods::formula_text(r)}});
    }
    Json gimbal = Json::array();
    Json claims = claims_json(f.structure, "structure", structure);
    for (const auto& g : f.gimbal) {
      const std::string condition = methods::gimbal_condition(f, g);
      gimbal.push_back({{"condition", condition},
                        {"determined", methods::gimbal_combination(f, g)},
                        {"formula", "atan2(" + methods::entry_text(g.y) + ", " +
                                        methods::entry_text(g.x) + ")"}});
      for (const auto* c : g.entries.claims()) {
        claims["claims"].push_back(
            claim_json(*c, structure_statement(*c, o.symbols, condition + ": ")));
      }
      for (const auto* c : g.invariance.claims()) {
        claims["claims"].push_back(
            claim_json(*c, condition + ": " + invariance_text(f, g) + ", " + c->statement()));
      }
    }
    claims["verdict"] = trig::to_string(f.verdict());
    Json j = matrix_json_header(o.subject);
    j["inverse"] = {{"note",
                     "asin, acos and atan2 are outside the kernel's fragment and the expression "
                     "syntax: the formulas are text; the kernel proves the structure they read"},
                    {"formulas", std::move(formulas)},
                    {"domain", domain},
                    {"gimbal_lock", {{"condition", lock}, {"cases", std::move(gimbal)}}},
                    {"structure", std::move(claims)}};
    out << j.dump(2) << '\n';
    return;
  }
  out << describe_matrix(o.subject) << '\n'
      << "angles: " << join_names(o.subject.angles, ", ") << '\n'
      << "inverse: the angles from the entries a_ij of R (asin, acos and atan2 are outside the "
         "kernel's expression syntax: these formulas are text, not checked expressions)\n";
  for (const auto& r : f.recovery) {
    out << "  " << f.names[r.rotation] << " = " << methods::formula_text(r) << '\n';
  }
  out << "domain: " << domain << '\n'
      << "gimbal lock: where " << lock << " only a combination of " << f.names[0] << " and "
      << f.names[2] << " is determined (choose " << f.names[2] << " = 0, say):\n";
  for (const auto& g : f.gimbal) {
    out << "  " << methods::gimbal_condition(f, g) << ": " << methods::gimbal_combination(f, g)
        << " = atan2(" << methods::entry_text(g.y) << ", " << methods::entry_text(g.x) << ")\n";
  }
  out << "\nstructure the formulas read, decided exactly by the trig normal form:\n";
  for (const auto* c : f.structure.claims()) out << "  " << claim_line(*c, structure(*c)) << '\n';
  for (const auto& g : f.gimbal) {
    const std::string condition = methods::gimbal_condition(f, g) + ": ";
    for (const auto* c : g.entries.claims()) {
      out << "  " << claim_line(*c, structure_statement(*c, o.symbols, condition)) << '\n';
    }
    const auto invariance = g.invariance.claims();
    out << "  " << condition << invariance_text(f, g) << ": "
        << trig::to_string(g.invariance.verdict()) << " (" << invariance.size() << " entries)\n";
    for (const auto* c : invariance) {
      if (c->verdict() != trig::Verdict::proved) {
        out << "    " << claim_line(*c, c->statement()) << '\n';
      }
    }
  }
  const std::vector<methods::Question> questions = methods::inverse_questions(f);
  out << "summary: the structure the formulas read: " << trig::to_string(f.verdict()) << " ("
      << methods::proved_questions(questions) << " of " << questions.size()
      << " claims proved); the formulas follow from it where " << factor << " > 0\n";
}

}  // namespace dc::report
