// `derivcheck prove LHS RHS`: decides one identity.

#include <memory>
#include <ostream>
#include <string>

#include <nlohmann/json.hpp>

#include "cli/commands.hpp"
#include "cli/exit_codes.hpp"
#include "cli/limit_options.hpp"
#include "diag/diagnostic.hpp"
#include "expr/parser.hpp"
#include "expr/printer.hpp"
#include "report/counterexample_json.hpp"
#include "report/text_writer.hpp"
#include "trig/decide.hpp"

namespace dc::cli {
namespace {

struct ProveOptions {
  std::string lhs;
  std::string rhs;
  std::string format = "text";
  LimitOptions limits;
};

std::string show(const GiNaC::ex& e, const expr::SymbolTable& symbols) {
  return expr::print(e, symbols);
}

std::string show_fraction(const trig::NormalForm& f, const expr::SymbolTable& symbols) {
  if (f.denominator.is_equal(GiNaC::ex(1))) return show(f.numerator, symbols);
  return "(" + show(f.numerator, symbols) + ")/(" + show(f.denominator, symbols) + ")";
}

// "  side conditions: a != 0, b != 0", nothing when there are none.
void print_conditions(std::ostream& out, const char* label,
                      const std::vector<GiNaC::ex>& conditions, const char* relation,
                      const expr::SymbolTable& symbols) {
  if (conditions.empty()) return;
  out << "  " << label << ":";
  const char* separator = " ";
  for (const auto& c : conditions) {
    out << separator << show(c, symbols) << relation;
    separator = ", ";
  }
  out << '\n';
}

void print_text(std::ostream& out, const trig::IdentityVerdict& v, const ProveOptions& o,
                const expr::SymbolTable& symbols) {
  out << trig::to_string(v.verdict()) << ": " << o.lhs << " = " << o.rhs << '\n';
  if (const auto& c = v.counterexample()) {
    out << "  counterexample:";
    const char* separator = " ";
    for (const auto& a : c->angles) {
      out << separator << a.name << " = ";
      if (a.exact_degrees) {
        out << a.degrees << "°";
      } else {
        out << a.exact_value << " ≈ " << a.degrees << "°";
      }
      separator = ", ";
    }
    out << (c->exact ? "  (the difference is exactly nonzero there)"
                     : "  (the difference is nonzero there to 60 digits)")
        << '\n';
    out << "    left  = " << c->left_value << '\n';
    out << "    right = " << c->right_value << '\n';
  }
  if (v.verdict() == trig::Verdict::proved && v.left_normal_form()) {
    out << "  normal form: " << show_fraction(*v.left_normal_form(), symbols) << '\n';
  }
  if (v.verdict() == trig::Verdict::refuted && v.left_normal_form() && v.right_normal_form()) {
    out << "  left normal form:  " << show_fraction(*v.left_normal_form(), symbols) << '\n';
    out << "  right normal form: " << show_fraction(*v.right_normal_form(), symbols) << '\n';
    if (v.difference()) {
      out << "  difference (left - right, over the common denominator): "
          << show(*v.difference(), symbols) << '\n';
    }
  }
  print_conditions(out, "side conditions", v.side_conditions(), " != 0", symbols);
  print_conditions(out, "real where", v.radicand_conditions(), " >= 0", symbols);
  out << (v.verdict() == trig::Verdict::unproved ? "  why: " : "  how: ") << v.reason() << '\n';
}

nlohmann::json to_json(const trig::IdentityVerdict& v, const ProveOptions& o,
                       const expr::SymbolTable& symbols) {
  nlohmann::json j;
  j["verdict"] = trig::to_string(v.verdict());
  j["lhs"] = o.lhs;
  j["rhs"] = o.rhs;
  j["reason"] = v.reason();
  j["side_conditions"] = nlohmann::json::array();
  for (const auto& s : v.side_conditions()) j["side_conditions"].push_back(show(s, symbols));
  j["radicand_conditions"] = nlohmann::json::array();
  for (const auto& s : v.radicand_conditions()) {
    j["radicand_conditions"].push_back(show(s, symbols));
  }
  if (const auto& c = v.counterexample()) j["counterexample"] = report::counterexample_json(*c);
  if (v.left_normal_form() && v.right_normal_form()) {
    j["normal_forms"] = {{"left", show_fraction(*v.left_normal_form(), symbols)},
                         {"right", show_fraction(*v.right_normal_form(), symbols)}};
    if (v.difference()) j["normal_forms"]["difference"] = show(*v.difference(), symbols);
  }
  return j;
}

int run_prove(const ProveOptions& o, Streams streams) {
  expr::SymbolTable symbols;
  expr::Parsed lhs, rhs;
  try {
    lhs = expr::parse_written(o.lhs, symbols, o.limits.limits);
  } catch (const expr::SourceError& e) {
    report::write_diagnostics(streams.err, {diag::error("<lhs>", e)});
    return exit_bad_input;
  }
  try {
    rhs = expr::parse_written(o.rhs, symbols, o.limits.limits);
  } catch (const expr::SourceError& e) {
    report::write_diagnostics(streams.err, {diag::error("<rhs>", e)});
    return exit_bad_input;
  }
  trig::DecideOptions options;
  options.work_units = o.limits.work_units;
  const trig::IdentityVerdict verdict = trig::IdentityDecider(options).decide(lhs, rhs);
  if (o.format == "json") {
    streams.out << to_json(verdict, o, symbols).dump(2) << '\n';
  } else {
    print_text(streams.out, verdict, o, symbols);
  }
  return verdict.proved() ? exit_ok : exit_failed;
}

}  // namespace

void add_prove_command(CLI::App& app, Streams streams, Action& selected) {
  auto options = std::make_shared<ProveOptions>();
  CLI::App* sub = app.add_subcommand(
      "prove",
      "Decide one identity LHS = RHS: PROVED, REFUTED (with a counterexample) or UNPROVED");
  sub->add_option("LHS", options->lhs, "Left side, e.g. 'cos(90deg + x)'")->required();
  sub->add_option("RHS", options->rhs, "Right side, e.g. '-sin(x)'")->required();
  sub->add_option("--format", options->format, "Output format")
      ->check(CLI::IsMember({"text", "json"}))
      ->capture_default_str();
  add_limit_options(*sub, options->limits, LimitScope::single_proofs);
  sub->callback([options, streams, &selected] {
    selected = [options, streams] { return run_prove(*options, streams); };
  });
}

}  // namespace dc::cli
