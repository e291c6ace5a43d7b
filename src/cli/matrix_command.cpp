// `derivcheck matrix SEQ`: the rotation matrix of a sequence of rotations
// about the coordinate axes, printed in several syntaxes, and optionally the
// claim that it is a rotation (R*R^T = I, det R = 1), decided exactly by the
// kernel or tested modulo a random prime for very long chains. Instead of R:
// its derivative with respect to one angle (--derivative), its first-order
// form for small angles (--small-angle), or the formulas that recover the
// angles from it (--inverse), each with the claims the kernel decides.

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <ostream>
#include <set>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli/commands.hpp"
#include "cli/exit_codes.hpp"
#include "cli/limit_options.hpp"
#include "expr/printer.hpp"
#include "expr/symbol_table.hpp"
#include "methods/conventions.hpp"
#include "methods/derivative.hpp"
#include "methods/inverse.hpp"
#include "methods/modular_rotation.hpp"
#include "methods/orthogonality.hpp"
#include "methods/rotation.hpp"
#include "methods/small_angle.hpp"
#include "trig/budget.hpp"
#include "trig/decide.hpp"
#include "trig/verdict.hpp"

namespace dc::cli {
namespace {

using methods::Convention;
using methods::Matrix3;
using Json = nlohmann::ordered_json;  // keys in the order of the contract

struct MatrixSettings {
  std::string sequence;
  bool intrinsic = false;  ///< the default; the flag only makes it explicit
  bool extrinsic = false;
  std::string angles;  ///< comma-separated; empty means the defaults
  bool active = false;
  std::string format = "text";
  std::string prove;  ///< "" or "orthogonal"
  std::string method = "normal-form";
  std::string derivative;  ///< the angle to differentiate by, or ""
  bool small_angle = false;
  bool inverse = false;
  std::uint64_t seed = 1963;
  int points = 4;
  LimitOptions limits;
};

/// A problem with the command line: printed on stderr, exit 2.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

constexpr const char* command_prefix = "derivcheck matrix: error: ";

// ----------------------------------------------------------------------------
// Angle names

bool is_identifier(std::string_view name) {
  auto letter = [](char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_'; };
  auto digit = [](char c) { return c >= '0' && c <= '9'; };
  if (name.empty() || !letter(name.front())) return false;
  for (const char c : name) {
    if (!letter(c) && !digit(c)) return false;
  }
  return true;
}

// The sequence as headers and messages show it: long chains cut short.
std::string shown_sequence(const std::string& sequence) {
  constexpr std::size_t shown = 36;
  if (sequence.size() <= shown) return sequence;
  return sequence.substr(0, shown) + "... (" + std::to_string(sequence.size()) + " rotations)";
}

// The angle's name in the expression syntax: `name` itself, or the ASCII
// name of a Greek letter ("ω" -> "omega"). Throws UsageError for anything
// parse_expression would not read back as that one symbol.
std::string checked_angle_name(const std::string& name, std::size_t index) {
  if (name.empty()) {
    throw UsageError("angle " + std::to_string(index + 1) + " in --angles is empty");
  }
  if (auto greek = expr::greek_letter_name(name)) return *greek;
  if (expr::is_reserved_name(name)) {
    throw UsageError("'" + name +
                     "' is reserved in the expression syntax and cannot name an angle");
  }
  if (!is_identifier(name)) {
    throw UsageError("angle name '" + name +
                     "' is not an identifier (ASCII letters, digits and _, not starting with a "
                     "digit, or one Greek letter)");
  }
  return name;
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
    throw UsageError("--angles gives " + std::to_string(names.size()) + " angle" +
                     (names.size() == 1 ? "" : "s") + " for " + std::to_string(rotations) +
                     " rotation" + (rotations == 1 ? "" : "s") + " in '" +
                     shown_sequence(settings.sequence) + "'; give one name per letter");
  }
  for (std::size_t i = 0; i < names.size(); ++i) names[i] = checked_angle_name(names[i], i);
  return names;
}

// Distinct names in order of first appearance: the parameters of generated
// code (the same name twice is the same angle).
std::vector<std::string> distinct(const std::vector<std::string>& names) {
  std::vector<std::string> result;
  std::set<std::string, std::less<>> seen;
  for (const auto& n : names) {
    if (seen.insert(n).second) result.push_back(n);
  }
  return result;
}

void check_parameter_names(const std::vector<std::string>& names, const std::string& format,
                           const std::string& function) {
  static const std::set<std::string, std::less<>> c_reserved{
      "auto",     "break",    "case",           "char",   "const",   "continue",
      "default",  "do",       "double",         "else",   "enum",    "extern",
      "float",    "for",      "goto",           "if",     "inline",  "int",
      "long",     "register", "restrict",       "return", "short",   "signed",
      "sizeof",   "static",   "struct",         "switch", "typedef", "union",
      "unsigned", "void",     "volatile",       "while",  "_Bool",   "_Complex",
      "m",        "pow",      "rotation_matrix"};
  static const std::set<std::string, std::less<>> python_reserved{"False",
                                                                  "None",
                                                                  "True",
                                                                  "and",
                                                                  "as",
                                                                  "assert",
                                                                  "async",
                                                                  "await",
                                                                  "break",
                                                                  "class",
                                                                  "continue",
                                                                  "def",
                                                                  "del",
                                                                  "elif",
                                                                  "else",
                                                                  "except",
                                                                  "finally",
                                                                  "for",
                                                                  "from",
                                                                  "global",
                                                                  "if",
                                                                  "import",
                                                                  "in",
                                                                  "is",
                                                                  "lambda",
                                                                  "nonlocal",
                                                                  "not",
                                                                  "or",
                                                                  "pass",
                                                                  "raise",
                                                                  "return",
                                                                  "try",
                                                                  "while",
                                                                  "with",
                                                                  "yield",
                                                                  "math",
                                                                  "rotation_matrix"};
  const auto* reserved = format == "c"        ? &c_reserved
                         : format == "python" ? &python_reserved
                                              : nullptr;
  if (reserved == nullptr) return;
  for (const auto& n : names) {
    if (reserved->count(n) != 0 || n == function) {
      throw UsageError("angle name '" + n + "' cannot be a parameter of the generated " +
                       (format == "c" ? "C" : "Python") +
                       " function (a keyword or a name it uses); choose another with --angles");
    }
  }
}

// ----------------------------------------------------------------------------
// Headers

std::string describe(const MatrixSettings& settings) {
  std::string s = "rotation " + shown_sequence(settings.sequence) + ", ";
  s += settings.extrinsic ? "extrinsic (about the fixed axes), "
                          : "intrinsic (about the moving axes), ";
  s += settings.active ? "active (column j = new axis j in old coordinates: x* = R x)"
                       : "passive (row i = new axis i in old coordinates: x = R x*)";
  return s;
}

std::string describe_short(const MatrixSettings& settings) {
  return "sequence " + shown_sequence(settings.sequence) + ", " +
         (settings.extrinsic ? "extrinsic" : "intrinsic") + ", " +
         (settings.active ? "active: column j is new axis j in old coordinates (x* = R x)"
                          : "passive: row i is new axis i in old coordinates (x = R x*)");
}

std::string join(const std::vector<std::string>& items, const std::string& separator) {
  std::string s;
  for (std::size_t i = 0; i < items.size(); ++i) s += (i == 0 ? "" : separator) + items[i];
  return s;
}

Json json_header(const MatrixSettings& settings, const std::vector<std::string>& names) {
  Json j;
  j["sequence"] = settings.sequence;
  j["convention"] = settings.extrinsic ? "extrinsic" : "intrinsic";
  j["passive"] = !settings.active;
  j["angles"] = names;
  return j;
}

// ----------------------------------------------------------------------------
// The matrix in each syntax

using Entries = std::array<std::array<std::string, 3>, 3>;

Entries print_entries(const Matrix3& m, const expr::SymbolTable& symbols, expr::Syntax syntax) {
  expr::PrintOptions options;
  options.syntax = syntax;
  Entries entries;
  for (std::size_t i = 0; i < 3; ++i) {
    for (std::size_t j = 0; j < 3; ++j) entries[i][j] = expr::print(m[i][j], symbols, options);
  }
  return entries;
}

void write_text_matrix(std::ostream& out, const Entries& e) {
  for (std::size_t i = 0; i < 3; ++i) {
    for (std::size_t j = 0; j < 3; ++j) {
      out << 'a' << (i + 1) << (j + 1) << " = " << e[i][j] << '\n';
    }
  }
}

// What generated code computes: its comment and, for C and Python, the
// function's name.
struct CodeTarget {
  std::string title;     ///< "Rotation matrix", "Derivative dR/domega of the rotation matrix"
  std::string function;  ///< "rotation_matrix", "rotation_matrix_d_omega"
};

CodeTarget code_target(const MatrixSettings& settings, const std::string& derivative_name) {
  if (!settings.derivative.empty()) {
    return {"Derivative dR/d" + derivative_name + " of the rotation matrix",
            "rotation_matrix_d_" + derivative_name};
  }
  if (settings.small_angle) {
    return {
        "First-order rotation matrix for small angles (exact to first order; the neglected "
        "terms are of second order in the angles)",
        "rotation_matrix_small_angle"};
  }
  return {"Rotation matrix", "rotation_matrix"};
}

void write_latex(std::ostream& out, const MatrixSettings& settings, const CodeTarget& target,
                 const Entries& e) {
  out << "% " << target.title << ", " << describe_short(settings) << ".\n"
      << "% Generated by derivcheck matrix; needs amsmath.\n"
      << "\\begin{bmatrix}\n";
  for (std::size_t i = 0; i < 3; ++i) {
    out << "  " << e[i][0] << " & " << e[i][1] << " & " << e[i][2] << (i < 2 ? " \\\\" : "")
        << '\n';
  }
  out << "\\end{bmatrix}\n";
}

void write_c(std::ostream& out, const MatrixSettings& settings, const CodeTarget& target,
             const std::vector<std::string>& names, const Entries& e) {
  std::vector<std::string> parameters;
  for (const auto& n : distinct(names)) parameters.push_back("double " + n);
  parameters.push_back("double m[3][3]");
  out << "/* " << target.title << ", " << describe_short(settings) << ".\n"
      << "   Generated by derivcheck matrix. */\n"
      << "#include <math.h>\n\n"
      << "void " << target.function << "(" << join(parameters, ", ") << ") {\n";
  for (std::size_t i = 0; i < 3; ++i) {
    for (std::size_t j = 0; j < 3; ++j) {
      out << "  m[" << i << "][" << j << "] = " << e[i][j] << ";\n";
    }
  }
  out << "}\n";
}

void write_python(std::ostream& out, const MatrixSettings& settings, const CodeTarget& target,
                  const std::vector<std::string>& names, const Entries& e) {
  out << "# " << target.title << ", " << describe_short(settings) << ".\n"
      << "# Generated by derivcheck matrix.\n"
      << "import math\n\n\n"
      << "def " << target.function << "(" << join(distinct(names), ", ") << "):\n"
      << "    return [\n";
  for (std::size_t i = 0; i < 3; ++i) {
    out << "        [" << e[i][0] << ", " << e[i][1] << ", " << e[i][2] << "],\n";
  }
  out << "    ]\n";
}

// ----------------------------------------------------------------------------
// --prove orthogonal --method normal-form

const char* overall_verdict(const methods::MatrixClaims& claims) {
  return trig::to_string(claims.verdict());
}

constexpr const char* budget_hint =
    "raise the work budget with --max-work, or use --method modular for a randomized test";

std::string counterexample_text(const trig::Counterexample& c) {
  std::vector<std::string> angles;
  for (const auto& a : c.angles) {
    angles.push_back(a.name + " = " + a.degrees + (a.exact_degrees ? "deg" : "deg (approx.)"));
  }
  return "counterexample: " + join(angles, ", ") + ": left " + c.left_value + ", right " +
         c.right_value;
}

// One claim's line: "STATEMENT: VERDICT" and, unless PROVED, why.
std::string claim_line(const methods::MatrixClaim& c, const std::string& statement) {
  std::string line = statement + ": " + trig::to_string(c.verdict());
  if (c.verdict() == trig::Verdict::unproved) {
    line += " (" + c.reason() + ")";
  } else if (c.verdict() == trig::Verdict::refuted && c.decision()->counterexample()) {
    line += " (" + counterexample_text(*c.decision()->counterexample()) + ")";
  }
  return line;
}

std::size_t proved_count(const methods::MatrixClaims& claims) {
  const auto all = claims.claims();
  return static_cast<std::size_t>(std::count_if(
      all.begin(), all.end(),
      [](const methods::MatrixClaim* c) { return c->verdict() == trig::Verdict::proved; }));
}

bool ran_out(const methods::MatrixClaims& claims) {
  const auto all = claims.claims();
  return claims.stopped_at().has_value() ||
         std::any_of(all.begin(), all.end(), [](const methods::MatrixClaim* c) {
           return c->decision() && methods::ran_out_of_work_budget(*c->decision());
         });
}

/// How a list of claims is introduced and summed up in text.
struct ClaimsText {
  std::string heading;  ///< "orthogonality, decided exactly by the trig normal form:"
  std::string summary;  ///< "R*R^T = I and det(R) = 1"
  std::string hint = budget_hint;
};

void write_summary(std::ostream& out, const methods::MatrixClaims& claims, const ClaimsText& text) {
  out << "summary: " << text.summary << ": " << overall_verdict(claims) << " ("
      << proved_count(claims) << " of " << claims.claims().size() << " claims proved)\n";
  if (ran_out(claims)) out << "hint: the work budget ran out; " << text.hint << '\n';
}

void write_proof_text(std::ostream& out, const methods::MatrixClaims& claims,
                      const ClaimsText& text) {
  out << '\n' << text.heading << '\n';
  for (const auto* c : claims.claims()) out << claim_line(*c, c->statement()) << '\n';
  write_summary(out, claims, text);
}

Json claim_json(const methods::MatrixClaim& c, const std::string& statement) {
  Json claim;
  claim["statement"] = statement;
  claim["verdict"] = trig::to_string(c.verdict());
  claim["reason"] = c.reason();
  if (c.decision() && c.decision()->counterexample()) {
    const trig::Counterexample& ce = *c.decision()->counterexample();
    Json angles = Json::object();
    for (const auto& a : ce.angles) angles[a.name] = a.degrees;
    claim["counterexample"] = {
        {"angles_degrees", angles}, {"left", ce.left_value}, {"right", ce.right_value}};
  }
  return claim;
}

// Each claim as `statement_of` states it (default: the claim's own statement).
Json proof_json(
    const methods::MatrixClaims& proof, const std::string& claim_name,
    const std::function<std::string(const methods::MatrixClaim&)>& statement_of =
        [](const methods::MatrixClaim& c) { return c.statement(); }) {
  Json claims = Json::array();
  for (const auto* c : proof.claims()) claims.push_back(claim_json(*c, statement_of(*c)));
  Json j;
  j["claim"] = claim_name;
  j["method"] = "normal-form";
  j["verdict"] = overall_verdict(proof);
  j["claims"] = std::move(claims);
  return j;
}

Json matrix_json(const Entries& e) {
  Json rows = Json::array();
  for (const auto& row : e) rows.push_back(Json(row));
  return rows;
}

trig::DecideOptions decide_options(const MatrixSettings& settings) {
  trig::DecideOptions options;
  options.work_units = settings.limits.work_units;
  return options;
}

// The computed matrix with the symbols it is printed with.
struct SymbolicMatrix {
  expr::SymbolTable symbols;
  std::vector<GiNaC::symbol> angles;           ///< one per rotation (repeats allowed)
  std::vector<GiNaC::symbol> distinct_angles;  ///< in order of first appearance
  Matrix3 r;
};

// Writes the matrix (or what was computed from it) in a code syntax.
void write_code(std::ostream& out, const MatrixSettings& settings, const CodeTarget& target,
                const std::vector<std::string>& names, const Matrix3& m,
                const expr::SymbolTable& symbols) {
  if (settings.format == "latex") {
    write_latex(out, settings, target, print_entries(m, symbols, expr::Syntax::latex));
  } else if (settings.format == "c") {
    write_c(out, settings, target, names, print_entries(m, symbols, expr::Syntax::c));
  } else {
    write_python(out, settings, target, names, print_entries(m, symbols, expr::Syntax::python));
  }
}

bool is_code_format(const std::string& format) { return format != "text" && format != "json"; }

// ----------------------------------------------------------------------------
// --derivative ANGLE

int run_derivative(const MatrixSettings& settings, Streams streams,
                   const std::vector<std::string>& names, const SymbolicMatrix& s,
                   const std::string& angle) {
  const GiNaC::symbol by = *s.symbols.find(angle);
  Matrix3 d;
  try {
    trig::Budget budget(settings.limits.work_units);
    d = methods::derivative(s.r, by, budget);
  } catch (const trig::BudgetExceeded& e) {
    streams.err << command_prefix << "cannot compute the derivative: " << e.what() << '\n';
    return exit_bad_input;
  }
  // R*R^T = I for every angle, so its derivative vanishes: a check of dR
  // that fails if any entry of it is wrong.
  const methods::MatrixClaims check =
      methods::prove_derivative_skew(s.r, d, decide_options(settings));
  const std::string identity = "dR*R^T + R*dR^T = 0";
  const ClaimsText text{"check: d(R*R^T)/d" + angle +
                            " = dR*R^T + R*dR^T = 0, since R*R^T = I "
                            "for every " +
                            angle + "; decided exactly by the trig normal form:",
                        identity, "raise the work budget with --max-work"};
  const int code = check.all_proved() ? exit_ok : exit_failed;
  auto& out = streams.out;
  if (is_code_format(settings.format)) {
    if (code != exit_ok) {
      streams.err << command_prefix << "the derivative failed its check " << identity << " ("
                  << overall_verdict(check) << "); no code is generated from it\n";
      return code;
    }
    write_code(out, settings, code_target(settings, angle), names, d, s.symbols);
  } else if (settings.format == "json") {
    Json j = json_header(settings, names);
    j["derivative"] = {{"angle", angle},
                       {"matrix", matrix_json(print_entries(d, s.symbols, expr::Syntax::text))},
                       {"check", proof_json(check, identity)}};
    out << j.dump(2) << '\n';
  } else {
    out << describe(settings) << '\n'
        << "angles: " << join(names, ", ") << '\n'
        << "derivative with respect to " << angle
        << " (each entry differentiated, then simplified by the trig normal form):\n";
    const Entries e = print_entries(d, s.symbols, expr::Syntax::text);
    for (std::size_t i = 0; i < 3; ++i) {
      for (std::size_t j = 0; j < 3; ++j) {
        out << "da" << (i + 1) << (j + 1) << "/d" << angle << " = " << e[i][j] << '\n';
      }
    }
    write_proof_text(out, check, text);
  }
  return code;
}

// ----------------------------------------------------------------------------
// --small-angle

constexpr const char* first_order_note =
    "exact to first order; the neglected terms are of second order in the angles";

int run_small_angle(const MatrixSettings& settings, Streams streams,
                    const std::vector<std::string>& names, const SymbolicMatrix& s) {
  const Matrix3 r1 = methods::first_order(s.r, s.distinct_angles);
  const methods::MatrixClaims check =
      methods::prove_first_order(s.r, r1, s.distinct_angles, decide_options(settings));
  const int code = check.all_proved() ? exit_ok : exit_failed;
  const std::string identity = "R1 - R vanishes to first order at zero angles";
  auto& out = streams.out;
  if (is_code_format(settings.format)) {
    if (code != exit_ok) {
      streams.err << command_prefix << "the first-order matrix failed its check (" << identity
                  << ": " << overall_verdict(check) << "); no code is generated from it\n";
      return code;
    }
    write_code(out, settings, code_target(settings, ""), names, r1, s.symbols);
    return code;
  }
  if (settings.format == "json") {
    Json j = json_header(settings, names);
    j["small_angle"] = {{"matrix", matrix_json(print_entries(r1, s.symbols, expr::Syntax::text))},
                        {"order", first_order_note},
                        {"check", proof_json(check, "first-order")}};
    out << j.dump(2) << '\n';
    return code;
  }
  out << describe(settings) << '\n'
      << "angles: " << join(names, ", ") << '\n'
      << "first-order matrix R1 for small angles (sin a -> a, cos a -> 1, products of two or more "
         "angles dropped): "
      << first_order_note << '\n';
  write_text_matrix(out, print_entries(r1, s.symbols, expr::Syntax::text));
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
  write_summary(out, check, {"", identity, "raise the work budget with --max-work"});
  out << "the rest, R - R1, is then of second order in the angles by Taylor's theorem (not a "
         "claim the kernel decides); R1 is not orthogonal: R1*R1^T = I only to first order\n";
  return code;
}

// ----------------------------------------------------------------------------
// --inverse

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

int run_inverse(const MatrixSettings& settings, Streams streams,
                const std::vector<std::string>& names, const SymbolicMatrix& s,
                methods::SequenceKind kind) {
  const std::array<GiNaC::symbol, 3> angles{s.angles[0], s.angles[1], s.angles[2]};
  const methods::InverseFormulas f =
      methods::derive_inverse(s.r, angles, kind, decide_options(settings));
  const bool tait_bryan = kind == methods::SequenceKind::tait_bryan;
  const std::string& middle = f.names[1];
  const std::string factor = (tait_bryan ? "cos(" : "sin(") + middle + ")";
  const std::string domain = methods::middle_domain(f) + " (where " + factor + " > 0); " +
                             f.names[0] + " and " + f.names[2] + " come out in (-180deg, 180deg]";
  const std::string lock = factor + " = 0";
  const int code = f.all_proved() ? exit_ok : exit_failed;
  const auto structure = [&](const methods::MatrixClaim& c) {
    return structure_statement(c, s.symbols, "");
  };

  auto& out = streams.out;
  if (settings.format == "json") {
    Json formulas = Json::array();
    for (const auto& r : f.recovery) {
      formulas.push_back({{"angle", f.names[r.rotation]}, {"formula", methods::formula_text(r)}});
    }
    Json gimbal = Json::array();
    Json claims = proof_json(f.structure, "structure", structure);
    for (const auto& g : f.gimbal) {
      const std::string condition = methods::gimbal_condition(f, g);
      gimbal.push_back({{"condition", condition},
                        {"determined", methods::gimbal_combination(f, g)},
                        {"formula", "atan2(" + methods::entry_text(g.y) + ", " +
                                        methods::entry_text(g.x) + ")"}});
      for (const auto* c : g.entries.claims()) {
        claims["claims"].push_back(
            claim_json(*c, structure_statement(*c, s.symbols, condition + ": ")));
      }
      for (const auto* c : g.invariance.claims()) {
        claims["claims"].push_back(
            claim_json(*c, condition + ": " + invariance_text(f, g) + ", " + c->statement()));
      }
    }
    claims["verdict"] = trig::to_string(f.verdict());
    Json j = json_header(settings, names);
    j["inverse"] = {{"note",
                     "asin, acos and atan2 are outside the kernel's fragment and the expression "
                     "syntax: the formulas are text; the kernel proves the structure they read"},
                    {"formulas", std::move(formulas)},
                    {"domain", domain},
                    {"gimbal_lock", {{"condition", lock}, {"cases", std::move(gimbal)}}},
                    {"structure", std::move(claims)}};
    out << j.dump(2) << '\n';
    return code;
  }
  out << describe(settings) << '\n'
      << "angles: " << join(names, ", ") << '\n'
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
  std::size_t proved = proved_count(f.structure);
  std::size_t total = f.structure.claims().size();
  for (const auto& g : f.gimbal) {
    const std::string condition = methods::gimbal_condition(f, g) + ": ";
    for (const auto* c : g.entries.claims()) {
      out << "  " << claim_line(*c, structure_statement(*c, s.symbols, condition)) << '\n';
    }
    const auto invariance = g.invariance.claims();
    out << "  " << condition << invariance_text(f, g) << ": " << overall_verdict(g.invariance)
        << " (" << invariance.size() << " entries)\n";
    for (const auto* c : invariance) {
      if (c->verdict() != trig::Verdict::proved) {
        out << "    " << claim_line(*c, c->statement()) << '\n';
      }
    }
    proved += proved_count(g.entries) + (g.invariance.all_proved() ? 1 : 0);
    total += g.entries.claims().size() + 1;
  }
  out << "summary: the structure the formulas read: " << trig::to_string(f.verdict()) << " ("
      << proved << " of " << total << " claims proved); the formulas follow from it where "
      << factor << " > 0\n";
  return code;
}

// ----------------------------------------------------------------------------
// Symbolic matrix (--method normal-form)

int run_symbolic(const MatrixSettings& settings, Streams streams,
                 const std::vector<methods::Axis>& axes, const std::vector<std::string>& names) {
  const bool proving = !settings.prove.empty();
  SymbolicMatrix s;
  std::vector<GiNaC::ex> angles;
  angles.reserve(names.size());
  for (const auto& n : names) {
    s.angles.push_back(s.symbols.declare(n));  // ω, φ, κ in order
    angles.emplace_back(s.angles.back());
  }
  for (const auto& n : distinct(names)) s.distinct_angles.push_back(*s.symbols.find(n));
  const expr::SymbolTable& symbols = s.symbols;

  Matrix3& r = s.r;
  try {
    trig::Budget budget(settings.limits.work_units);
    r = methods::rotation_matrix(
        axes, angles, settings.extrinsic ? Convention::extrinsic : Convention::intrinsic, budget);
  } catch (const trig::BudgetExceeded& e) {
    if (!proving) {
      streams.err << command_prefix << "cannot compute the matrix: " << e.what() << '\n';
      return exit_bad_input;
    }
    const std::string reason = std::string("R was not computed: ") + e.what();
    if (settings.format == "json") {
      Json j = json_header(settings, names);
      j["matrix"] = nullptr;
      j["proof"] = {{"claim", "orthogonal"},
                    {"method", "normal-form"},
                    {"verdict", trig::to_string(trig::Verdict::unproved)},
                    {"reason", reason},
                    {"claims", Json::array()}};
      streams.out << j.dump(2) << '\n';
    } else {
      streams.out << describe(settings) << '\n'
                  << "summary: R*R^T = I and det(R) = 1: "
                  << trig::to_string(trig::Verdict::unproved) << " (" << reason << ")\n"
                  << "hint: the work budget ran out; " << budget_hint << '\n';
    }
    return exit_failed;
  }
  if (settings.active) r = methods::transpose(r);

  if (!settings.derivative.empty()) {
    return run_derivative(settings, streams, names, s, settings.derivative);
  }
  if (settings.small_angle) return run_small_angle(settings, streams, names, s);
  if (settings.inverse) {
    return run_inverse(settings, streams, names, s, methods::sequence_kind(axes));
  }

  std::optional<methods::OrthogonalityProof> proof;
  if (proving) proof = methods::prove_orthogonal(r, decide_options(settings));
  const ClaimsText orthogonality{"orthogonality, decided exactly by the trig normal form:",
                                 "R*R^T = I and det(R) = 1"};

  auto& out = streams.out;
  if (settings.format == "json") {
    Json j = json_header(settings, names);
    j["matrix"] = matrix_json(print_entries(r, symbols, expr::Syntax::text));
    if (proof) j["proof"] = proof_json(*proof, "orthogonal");
    out << j.dump(2) << '\n';
  } else if (is_code_format(settings.format)) {
    write_code(out, settings, code_target(settings, ""), names, r, symbols);
  } else {
    out << describe(settings) << '\n' << "angles: " << join(names, ", ") << '\n';
    write_text_matrix(out, print_entries(r, symbols, expr::Syntax::text));
    if (proof) write_proof_text(out, *proof, orthogonality);
  }
  return !proof || proof->all_proved() ? exit_ok : exit_failed;
}

// ----------------------------------------------------------------------------
// --prove orthogonal --method modular: no GiNaC expression at all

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

int run_modular(const MatrixSettings& settings, Streams streams,
                const std::vector<methods::Axis>& axes, const std::vector<std::string>& names) {
  methods::AngleChain chain;
  chain.axes = axes;
  chain.convention = settings.extrinsic ? Convention::extrinsic : Convention::intrinsic;
  std::map<std::string, std::size_t, std::less<>> index;
  chain.angle_of.reserve(names.size());
  for (const auto& n : names) {
    const auto [it, inserted] = index.try_emplace(n, index.size());
    chain.angle_of.push_back(it->second);
  }
  chain.angle_count = index.size();

  methods::ModularMatrixFunction matrix;
  matrix.angle_count = chain.angle_count;
  matrix.entry_degree = chain.axes.size();
  const bool active = settings.active;
  matrix.evaluate = [&chain, active](const trig::modular::Field& field,
                                     std::span<const trig::modular::UnitPoint> points) {
    methods::ModularMatrix m = methods::evaluate_modular(chain, field, points);
    if (active) {
      for (std::size_t i = 0; i < 3; ++i) {
        for (std::size_t j = i + 1; j < 3; ++j) std::swap(m[i][j], m[j][i]);
      }
    }
    return m;
  };
  methods::ModularOptions options;
  options.seed = settings.seed;
  options.points = settings.points;
  const methods::ModularOrthogonality result = methods::check_orthogonal_modular(matrix, options);
  const bool holds = result.all_hold();

  auto& out = streams.out;
  if (settings.format == "json") {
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
    Json j = json_header(settings, names);
    j["proof"] = {{"claim", "orthogonal"},
                  {"method", "modular"},
                  {"verdict", holds ? holds_word : refuted_word},
                  {"prime_bits", result.prime_bits},
                  {"seed", settings.seed},
                  {"note",
                   "randomized identity test with exact arithmetic, not a proof; the "
                   "matrix itself is not computed"},
                  {"claims", std::move(claims)}};
    out << j.dump(2) << '\n';
  } else {
    out << describe(settings) << '\n'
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
  return holds ? exit_ok : exit_failed;
}

// ----------------------------------------------------------------------------

int run_matrix(const MatrixSettings& settings, Streams streams) {
  try {
    const std::vector<methods::Axis> axes = [&] {
      try {
        return methods::parse_sequence(settings.sequence);
      } catch (const std::invalid_argument& e) {
        throw UsageError(std::string("invalid rotation sequence '") +
                         shown_sequence(settings.sequence) + "': " + e.what());
      }
    }();
    const std::vector<std::string> names = angle_names(settings, axes.size());
    const bool modular = settings.method == "modular";
    if (modular && settings.prove.empty()) {
      throw UsageError(
          "--method modular tests a claim and does not compute the matrix; add --prove orthogonal");
    }
    const bool code_format = is_code_format(settings.format);
    if (code_format && !settings.prove.empty()) {
      throw UsageError("--prove prints verdicts; use it with --format text or json");
    }
    MatrixSettings resolved = settings;
    const bool derived = !settings.derivative.empty() || settings.small_angle || settings.inverse;
    if (derived && !settings.prove.empty()) {
      throw UsageError(
          "--prove orthogonal is about R itself; use it without --derivative, --small-angle and "
          "--inverse (each of them decides its own check)");
    }
    if (!settings.derivative.empty()) {
      resolved.derivative = checked_angle_name(settings.derivative, 0);
      if (std::find(names.begin(), names.end(), resolved.derivative) == names.end()) {
        throw UsageError("--derivative " + settings.derivative + ": not an angle of '" +
                         shown_sequence(settings.sequence) +
                         "' (its angles: " + join(distinct(names), ", ") + ")");
      }
    }
    if (settings.inverse) {
      if (methods::sequence_kind(axes) == methods::SequenceKind::other) {
        throw UsageError(
            "--inverse needs three rotations with consecutive axes distinct: a "
            "Tait-Bryan sequence such as xyz or a proper Euler sequence such as zxz, "
            "not '" +
            shown_sequence(settings.sequence) + "'");
      }
      if (distinct(names).size() != 3) {
        throw UsageError("--inverse needs three different angles, not " + join(names, ", "));
      }
      if (code_format) {
        throw UsageError(
            "--inverse prints formulas in asin and atan2 as text; use it with "
            "--format text or json");
      }
    }
    check_parameter_names(distinct(names), settings.format,
                          code_target(resolved, resolved.derivative).function);
    return modular ? run_modular(resolved, streams, axes, names)
                   : run_symbolic(resolved, streams, axes, names);
  } catch (const UsageError& e) {
    streams.err << command_prefix << e.what() << '\n';
    return exit_usage;
  }
}

}  // namespace

void add_matrix_command(CLI::App& app, Streams streams, Action& selected) {
  auto settings = std::make_shared<MatrixSettings>();
  CLI::App* sub = app.add_subcommand(
      "matrix",
      "Print the rotation matrix of a sequence of rotations about the axes x, y, z, and "
      "optionally prove it orthogonal");
  sub->add_option("SEQ", settings->sequence,
                  "Rotation axes in order, e.g. xyz (the paper's omega-phi-kappa), zxz, or a "
                  "longer chain; the first angle turns about the first letter; a repeated letter "
                  "(xx) composes into one turn through the sum")
      ->required();
  auto* intrinsic = sub->add_flag("--intrinsic", settings->intrinsic,
                                  "Rotate about the moving axes, as in the paper (default)");
  auto* extrinsic =
      sub->add_flag("--extrinsic", settings->extrinsic, "Rotate about the fixed axes");
  intrinsic->excludes(extrinsic);
  sub->add_option("--angles", settings->angles,
                  "Comma-separated angle names, one per letter (default omega,phi,kappa for "
                  "three letters, t1,...,tn otherwise)");
  sub->add_flag("--active", settings->active,
                "Print the active matrix (the transpose: columns are the new axes)");
  sub->add_option("--format", settings->format, "Output syntax")
      ->check(CLI::IsMember({"text", "json", "latex", "c", "python"}))
      ->capture_default_str();
  sub->add_option("--prove", settings->prove,
                  "Claim to decide: orthogonal (R*R^T = I entry by entry, and det R = 1)")
      ->check(CLI::IsMember({"orthogonal"}));
  auto* derivative =
      sub->add_option("--derivative", settings->derivative,
                      "Print dR/dANGLE instead of R (every entry differentiated and simplified, "
                      "as used to linearize the collinearity equations), with the check "
                      "dR*R^T + R*dR^T = 0 decided")
          ->option_text("ANGLE");
  auto* small_angle = sub->add_flag(
      "--small-angle", settings->small_angle,
      "Print the first-order matrix for small angles (sin a -> a, cos a -> 1, products of angles "
      "dropped), with its agreement with R to first order decided");
  auto* inverse = sub->add_flag(
      "--inverse", settings->inverse,
      "Print the formulas that recover the angles from the entries (asin/acos, atan2), their "
      "domain and the gimbal-lock case, with the structure they read decided");
  derivative->excludes(small_angle)->excludes(inverse);
  small_angle->excludes(inverse);
  sub->add_option("--method", settings->method,
                  "normal-form: exact proof; modular: randomized test mod a prime, O(n) for long "
                  "chains (the matrix is not printed)")
      ->check(CLI::IsMember({"normal-form", "modular"}))
      ->capture_default_str();
  sub->add_option("--seed", settings->seed, "Seed of the modular test's prime and points")
      ->capture_default_str();
  sub->add_option("--points", settings->points, "Random points of the modular test")
      ->check(CLI::Range(1, 64))
      ->capture_default_str();
  add_limit_options(*sub, settings->limits, LimitScope::single_proofs);
  sub->callback([&selected, settings, streams] {
    selected = [settings, streams] { return run_matrix(*settings, streams); };
  });
}

}  // namespace dc::cli
