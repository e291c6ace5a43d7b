// `derivcheck prove LHS RHS`: decides one identity; `prove --file FILE`
// decides one a line (cli/identity_list.hpp), in one process.

#include <algorithm>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli/commands.hpp"
#include "cli/exit_codes.hpp"
#include "cli/identity_list.hpp"
#include "cli/limit_options.hpp"
#include "diag/diagnostic.hpp"
#include "expr/parser.hpp"
#include "expr/printer.hpp"
#include "io/regular_file.hpp"
#include "report/counterexample_json.hpp"
#include "report/text_writer.hpp"
#include "trig/decide.hpp"

namespace dc::cli {
namespace {

struct ProveOptions {
  std::string lhs;
  std::string rhs;
  std::string file;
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

nlohmann::json to_json(const trig::IdentityVerdict& v, const std::string& lhs,
                       const std::string& rhs, const expr::SymbolTable& symbols) {
  nlohmann::json j;
  j["verdict"] = trig::to_string(v.verdict());
  j["lhs"] = lhs;
  j["rhs"] = rhs;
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

// One line of text: "FILE:LINE: VERDICT: lhs = rhs", then the counterexample
// or why it is unproved.
void print_line(std::ostream& out, const std::string& file, const IdentityLine& identity,
                const trig::IdentityVerdict& v) {
  out << file << ':' << identity.line << ": " << trig::to_string(v.verdict()) << ": "
      << identity.lhs << " = " << identity.rhs;
  if (const auto& c = v.counterexample()) {
    out << "  counterexample:";
    const char* separator = " ";
    for (const auto& a : c->angles) {
      out << separator << a.name << " = " << (a.exact_degrees ? a.degrees : a.exact_value)
          << (a.exact_degrees ? "°" : "");
      separator = ", ";
    }
  } else if (v.verdict() == trig::Verdict::unproved) {
    out << "  why: " << v.reason();
  }
  out << '\n';
}

int run_prove_file(const ProveOptions& o, Streams streams) {
  std::string text;
  try {
    text = io::read_regular_file(o.file, o.limits.max_file_bytes);
  } catch (const io::ReadError& e) {
    report::write_diagnostics(streams.err, {diag::error(o.file, {1, 1}, e.message())});
    return exit_bad_input;
  }
  IdentityList list = split_identity_list(text, o.file);
  if (list.identities.empty() && list.problems.empty()) {
    list.problems.push_back(diag::error(o.file, {1, 1}, "no identity `lhs = rhs` in this file"));
  }
  trig::DecideOptions options;
  options.work_units = o.limits.work_units;
  const trig::IdentityDecider decider(options);
  std::size_t counts[3] = {0, 0, 0};  // proved, refuted, unproved
  std::vector<diag::Diagnostic> problems = std::move(list.problems);
  for (const IdentityLine& identity : list.identities) {
    expr::SymbolTable symbols;  // each line its own symbols
    expr::Parsed lhs, rhs;
    try {
      lhs = expr::parse_written(identity.lhs, symbols, o.limits.limits, identity.lhs_at);
      rhs = expr::parse_written(identity.rhs, symbols, o.limits.limits, identity.rhs_at);
    } catch (const expr::SourceError& e) {
      problems.push_back(diag::error(o.file, e));
      continue;
    }
    const trig::IdentityVerdict verdict = decider.decide(lhs, rhs);
    ++counts[verdict.proved() ? 0 : verdict.verdict() == trig::Verdict::refuted ? 1 : 2];
    if (o.format == "json") {
      nlohmann::json j{{"file", o.file}, {"line", identity.line}};
      j.update(to_json(verdict, identity.lhs, identity.rhs, symbols));
      streams.out << j.dump() << '\n';
    } else {
      print_line(streams.out, o.file, identity, verdict);
    }
  }
  // Problems in file order, after the verdicts so stdout stays one a line.
  std::stable_sort(problems.begin(), problems.end(),
                   [](const auto& a, const auto& b) { return a.position.line < b.position.line; });
  report::write_diagnostics(streams.err, problems);
  if (o.format != "json") {
    const std::size_t total = counts[0] + counts[1] + counts[2];
    streams.out << "summary: " << total << (total == 1 ? " identity: " : " identities: ")
                << counts[0] << " proved, " << counts[1] << " refuted, " << counts[2]
                << " unproved";
    if (!problems.empty()) {
      streams.out << "; " << problems.size() << (problems.size() == 1 ? " line" : " lines")
                  << " not read";
    }
    streams.out << '\n';
  }
  if (!problems.empty()) return exit_bad_input;
  return counts[1] + counts[2] == 0 && counts[0] > 0 ? exit_ok : exit_failed;
}

int run_prove(const ProveOptions& o, Streams streams) {
  if (!o.file.empty()) return run_prove_file(o, streams);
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
    streams.out << to_json(verdict, o.lhs, o.rhs, symbols).dump(2) << '\n';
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
  CLI::Option* lhs = sub->add_option("LHS", options->lhs, "Left side, e.g. 'cos(90deg + x)'");
  CLI::Option* rhs = sub->add_option("RHS", options->rhs, "Right side, e.g. '-sin(x)'");
  CLI::Option* file = sub->add_option(
      "--file", options->file,
      "Decide every line `lhs = rhs` of FILE ('#' comments, blank lines skipped), one verdict a "
      "line (JSON lines with --format json); exit 0 only if all are PROVED");
  lhs->excludes(file);
  rhs->excludes(file);
  sub->add_option("--format", options->format, "Output format")
      ->check(CLI::IsMember({"text", "json"}))
      ->capture_default_str();
  add_limit_options(*sub, options->limits, LimitScope::single_proofs);
  sub->callback([options, streams, &selected, lhs, rhs, file] {
    if (file->count() == 0 && (lhs->count() == 0 || rhs->count() == 0)) {
      throw CLI::RequiredError("LHS and RHS (or --file FILE)");
    }
    selected = [options, streams] { return run_prove(*options, streams); };
  });
}

}  // namespace dc::cli
