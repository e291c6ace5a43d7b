// Soundness: no false statement is PROVED. Random true identities and the
// paper's derivation are mutated (a coefficient, a sign, an angle multiple, a
// sin for a cos, one angle for another, a rule); every mutation that changes
// the statement must come out REFUTED or UNPROVED, from the decider, the
// kernel and the command line. A mutation that happens to be equivalent
// (cos(-x) for cos(x)) may stay PROVED: the kernel must prove the mutated
// expression equal to the original for it to count as one, and an
// independent numeric evaluation (GiNaC's floats, no normal form) must agree.

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstddef>
#include <filesystem>
#include <fstream>
#include <memory>
#include <numbers>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "derivation/loader.hpp"
#include "derivation/model.hpp"
#include "expr/parser.hpp"
#include "kernel/check.hpp"
#include "support/test_support.hpp"
#include "trig/decide.hpp"

namespace dc::test {
namespace {

// Fewer cases where every allocation is checked; the same generator.
#if defined(__SANITIZE_ADDRESS__) || !defined(NDEBUG)
constexpr int identity_cases = 150;
constexpr int step_cases = 24;
#else
constexpr int identity_cases = 600;
constexpr int step_cases = 90;
#endif

bool is_identifier_char(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_';
}

// ------------------------------------------------------------------ mutations

struct Mutation {
  std::string text;
  std::string what;  ///< for failure messages
};

// Where `word` stands alone in `text` (not inside a longer identifier).
std::vector<std::size_t> occurrences(const std::string& text, const std::string& word) {
  std::vector<std::size_t> at;
  for (std::size_t i = text.find(word); i != std::string::npos; i = text.find(word, i + 1)) {
    const bool before = i > 0 && is_identifier_char(text[i - 1]);
    const bool after = i + word.size() < text.size() && is_identifier_char(text[i + word.size()]);
    if (!before && !after) at.push_back(i);
  }
  return at;
}

// The index of the ')' closing the '(' at `open`.
std::size_t closing(const std::string& text, std::size_t open) {
  int depth = 0;
  for (std::size_t i = open; i < text.size(); ++i) {
    if (text[i] == '(') ++depth;
    if (text[i] == ')' && --depth == 0) return i;
  }
  return std::string::npos;
}

// One small change to an expression of the syntax that keeps it parseable:
// a number (a coefficient or an angle in degrees), a sign, sin for cos, one
// angle name for another, or an angle shifted by 15 degrees.
std::optional<Mutation> mutate(const std::string& text, Random& random,
                               const std::vector<std::string>& angles) {
  std::vector<Mutation> candidates;
  // Numbers: n -> n + 1, n - 1, 2n (with "deg": n + 15).
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (!std::isdigit(static_cast<unsigned char>(text[i])) ||
        (i > 0 && is_identifier_char(text[i - 1]))) {
      continue;
    }
    std::size_t end = i;
    while (end < text.size() && std::isdigit(static_cast<unsigned char>(text[end]))) ++end;
    const long n = std::stol(text.substr(i, end - i));
    const bool degrees = text.compare(end, 3, "deg") == 0;
    for (const long m : {n + 1, n - 1, 2 * n, degrees ? n + 15 : n + 2}) {
      if (m < 0 || m == n) continue;
      candidates.push_back({text.substr(0, i) + std::to_string(m) + text.substr(end),
                            "number " + std::to_string(n) + " -> " + std::to_string(m)});
    }
    i = end;
  }
  // Signs: a binary + or - flipped; a minus put before a function.
  for (std::size_t i = 1; i < text.size(); ++i) {
    if (text[i] != '+' && text[i] != '-') continue;
    std::size_t before = i;
    while (before > 0 && text[before - 1] == ' ') --before;
    if (before == 0 || !(is_identifier_char(text[before - 1]) || text[before - 1] == ')')) continue;
    std::string flipped = text;
    flipped[i] = text[i] == '+' ? '-' : '+';
    candidates.push_back({flipped, "sign flipped at " + std::to_string(i)});
  }
  for (const std::string function : {"sin", "cos"}) {
    const std::string other = function == "sin" ? "cos" : "sin";
    for (const std::size_t at : occurrences(text, function)) {
      candidates.push_back(
          {text.substr(0, at) + "-" + text.substr(at), "minus before " + function});
      candidates.push_back(
          {text.substr(0, at) + other + text.substr(at + 3), function + " -> " + other});
      const std::size_t close = closing(text, at + 3);
      if (close != std::string::npos) {
        candidates.push_back({text.substr(0, close) + " + 15deg" + text.substr(close),
                              "argument of " + function + " + 15deg"});
      }
    }
  }
  // Angles: one for another; the whole value shifted.
  for (const std::string& angle : angles) {
    for (const std::size_t at : occurrences(text, angle)) {
      for (const std::string& other : angles) {
        if (other == angle) continue;
        candidates.push_back(
            {text.substr(0, at) + other + text.substr(at + angle.size()), angle + " -> " + other});
      }
    }
  }
  candidates.push_back({"(" + text + ") + 15deg", "+ 15deg"});
  candidates.push_back({"-(" + text + ")", "negated"});
  return pick(random, candidates);
}

// ------------------------------------------------------------------ oracles

struct Oracle {
  explicit Oracle(std::vector<std::string> angle_names) : names(std::move(angle_names)) {
    for (const auto& n : names) (void)symbols.declare(n);
  }
  GiNaC::ex parse(const std::string& text) { return expr::parse_expression(text, symbols); }

  trig::IdentityVerdict decide(const GiNaC::ex& lhs, const GiNaC::ex& rhs) const {
    return trig::IdentityDecider().decide(lhs, rhs);
  }

  // True when lhs and rhs differ numerically at one of a few points of
  // (0, 90) degrees; GiNaC's floating-point evaluation shares nothing with
  // the normal form. Points near a pole are skipped.
  bool differ_numerically(const GiNaC::ex& lhs, const GiNaC::ex& rhs) const {
    for (const double degrees : {13.0, 37.5, 61.25, 79.0, 3.7}) {
      GiNaC::exmap at;
      double step = 0;
      for (const auto& s : symbols.symbols()) {
        at[s] = GiNaC::numeric((degrees + step) * std::numbers::pi / 180);
        step += 7.3;
      }
      try {
        const GiNaC::ex l = GiNaC::evalf(lhs.subs(at));
        const GiNaC::ex r = GiNaC::evalf(rhs.subs(at));
        if (!GiNaC::is_a<GiNaC::numeric>(l) || !GiNaC::is_a<GiNaC::numeric>(r)) continue;
        const double a = GiNaC::ex_to<GiNaC::numeric>(l).to_double();
        const double b = GiNaC::ex_to<GiNaC::numeric>(r).to_double();
        if (std::abs(a) > 1e6 || std::abs(b) > 1e6) continue;
        if (std::abs(a - b) > 1e-9 * (1 + std::abs(a) + std::abs(b))) return true;
      } catch (const std::exception&) {
        continue;
      }
    }
    return false;
  }

  std::vector<std::string> names;
  expr::SymbolTable symbols{false};
};

// Whether a mutated expression still means the original: the kernel proves
// them equal, and the numbers agree (a kernel that "proved" two different
// expressions equal would hide a false statement here).
bool equivalent(Oracle& oracle, const GiNaC::ex& original, const GiNaC::ex& mutated,
                const std::string& what) {
  const bool proved = oracle.decide(mutated, original).proved();
  const bool differ = oracle.differ_numerically(mutated, original);
  EXPECT_FALSE(proved && differ) << "the kernel proves a different expression equal: " << what;
  return proved;
}

// ------------------------------------------------------------------ identities

// A true identity in angles A and B (linear in x and y, plus a multiple of
// 15 degrees).
struct Identity {
  std::string lhs, rhs;
};

std::string random_angle(Random& random) {
  int a = 0, b = 0;
  while (a == 0 && b == 0) {
    a = uniform(random, -2, 2);
    b = uniform(random, -1, 1);
  }
  std::string angle;
  const auto term = [&](int c, const char* symbol) {
    if (c == 0) return;
    if (!angle.empty()) angle += c > 0 ? " + " : " - ";
    if (angle.empty() && c < 0) angle += "-";
    if (std::abs(c) != 1) angle += std::to_string(std::abs(c)) + "*";
    angle += symbol;
  };
  term(a, "x");
  term(b, "y");
  const int k = uniform(random, -6, 6);
  if (k != 0) angle += (k > 0 ? " + " : " - ") + std::to_string(15 * std::abs(k)) + "deg";
  return angle;
}

Identity random_identity(Random& random) {
  const std::string A = "(" + random_angle(random) + ")";
  const std::string B = "(" + random_angle(random) + ")";
  const int c = uniform(random, 2, 5);
  const std::string C = std::to_string(c);
  switch (uniform(random, 0, 9)) {
    case 0:
      return {"sin(" + A + " + " + B + ")", "sin" + A + "*cos" + B + " + cos" + A + "*sin" + B};
    case 1:
      return {"cos(" + A + " + " + B + ")", "cos" + A + "*cos" + B + " - sin" + A + "*sin" + B};
    case 2:
      return {C + "*sin" + A + "^2 + " + C + "*cos" + A + "^2", C};
    case 3:
      return {"cos(2*" + A + ")", "1 - 2*sin" + A + "^2"};
    case 4:
      return {"sin(2*" + A + ")", "2*sin" + A + "*cos" + A};
    case 5:
      return {"tan" + A, "sin" + A + "/cos" + A};
    case 6:
      return {"cos" + A, "sin(" + A + " + 90deg)"};
    case 7:
      return {"sin" + A + "*sin" + B,
              "(cos(" + A + " - " + B + ") - cos(" + A + " + " + B + "))/2"};
    case 8:
      return {"cos(3*" + A + ")", "4*cos" + A + "^3 - 3*cos" + A};
    default:
      return {"(sin" + A + " + " + C + "*cos" + B + ")^2",
              "sin" + A + "^2 + " + std::to_string(2 * c) + "*sin" + A + "*cos" + B + " + " +
                  std::to_string(c * c) + "*cos" + B + "^2"};
  }
}

TEST(HardeningSoundness, TheIdentityGeneratorMakesTrueIdentities) {
  Random random(20261212);
  Oracle oracle({"x", "y"});
  for (int i = 0; i < 40; ++i) {
    const Identity id = random_identity(random);
    const GiNaC::ex lhs = oracle.parse(id.lhs), rhs = oracle.parse(id.rhs);
    EXPECT_TRUE(oracle.decide(lhs, rhs).proved()) << id.lhs << " = " << id.rhs;
    EXPECT_FALSE(oracle.differ_numerically(lhs, rhs)) << id.lhs << " = " << id.rhs;
  }
}

TEST(HardeningSoundness, NoFalseIdentityIsProved) {
  Random random(6);
  Oracle oracle({"x", "y"});
  int false_ones = 0, equivalent_ones = 0;
  std::vector<Identity> for_the_command_line;
  for (int i = 0; i < identity_cases; ++i) {
    const Identity id = random_identity(random);
    const bool left = uniform(random, 0, 1) == 0;
    const std::string& side = left ? id.lhs : id.rhs;
    const Mutation m = *mutate(side, random, oracle.names);
    const GiNaC::ex original = oracle.parse(side), mutated = oracle.parse(m.text);
    const std::string what = id.lhs + " = " + id.rhs + " with " + m.what + ": " + m.text;
    if (equivalent(oracle, original, mutated, what)) {
      ++equivalent_ones;
      continue;
    }
    ++false_ones;
    const Identity wrong = left ? Identity{m.text, id.rhs} : Identity{id.lhs, m.text};
    const trig::IdentityVerdict v = oracle.decide(oracle.parse(wrong.lhs), oracle.parse(wrong.rhs));
    EXPECT_NE(v.verdict(), trig::Verdict::proved) << "PROVED a false identity: " << what;
    if (for_the_command_line.size() < 8) for_the_command_line.push_back(wrong);
  }
  EXPECT_GT(false_ones, identity_cases * 3 / 4);
  RecordProperty("false_identities", false_ones);
  RecordProperty("equivalent_mutations", equivalent_ones);
  for (const Identity& wrong : for_the_command_line) {
    const RunResult r = run_derivcheck({"prove", wrong.lhs, wrong.rhs});
    EXPECT_EQ(r.exit_code, 1) << wrong.lhs << " = " << wrong.rhs << "\n" << r.out << r.err;
    EXPECT_NE(r.out.rfind("PROVED", 0), 0u) << r.out;
  }
}

// A mutation that does not change the value (cos(-x) for cos(x)) is not a
// false statement, and the kernel proves it.
TEST(HardeningSoundness, EquivalentMutationsAreRecognized) {
  Oracle oracle({"x", "y"});
  EXPECT_TRUE(equivalent(oracle, oracle.parse("cos(x)"), oracle.parse("cos(-x)"), "cos(-x)"));
  EXPECT_TRUE(equivalent(oracle, oracle.parse("sin(x)"), oracle.parse("-sin(x + 180deg)"), "sin"));
  EXPECT_FALSE(equivalent(oracle, oracle.parse("sin(x)"), oracle.parse("sin(x + 15deg)"), "15"));
}

// ------------------------------------------------------------------ derivation steps

// A spherical derivation file as its part before the first step and one
// text per [[steps]] table (with its claims).
struct StepFile {
  std::string preamble;
  std::vector<std::string> steps;
};

StepFile split_steps(const std::string& text) {
  const std::string marker = "\n[[steps]]\n";
  StepFile file;
  std::size_t at = text.find(marker);
  file.preamble = text.substr(0, at + 1);
  while (at != std::string::npos) {
    const std::size_t next = text.find(marker, at + 1);
    file.steps.push_back(text.substr(at + 1, next == std::string::npos ? next : next - at));
    at = next;
  }
  return file;
}

struct Line {
  std::size_t start, end;  ///< of the value, inside the quotes
};

// The quoted values of the lines of `step` that start with `key`.
std::vector<Line> values_of(const std::string& step, const std::string& key) {
  std::vector<Line> lines;
  for (std::size_t at = step.find("\n" + key); at != std::string::npos;
       at = step.find("\n" + key, at + 1)) {
    const std::size_t open = step.find_first_of("'\"", at + 1);
    const std::size_t close = step.find(step[open], open + 1);
    lines.push_back({open + 1, close});
  }
  return lines;
}

struct StepMutation {
  std::string step;  ///< the mutated [[steps]] table
  std::string what;
};

// One claim's value, the result or the rule of `step`, changed; nullopt
// when the change is equivalent (the kernel proves it equal).
std::optional<StepMutation> mutate_step(const std::string& step, Random& random, Oracle& oracle) {
  const int kind = uniform(random, 0, 2);
  const std::vector<Line> lines = values_of(step, kind == 0   ? "value = "
                                                  : kind == 1 ? "result = "
                                                              : "rule = ");
  if (lines.empty()) return std::nullopt;
  const Line line = pick(random, lines);
  const std::string original = step.substr(line.start, line.end - line.start);
  std::string changed;
  if (kind == 2) {
    std::vector<std::string> others;
    for (const auto rule : derivation::rule_names) {
      if (rule != original) others.emplace_back(rule);
    }
    changed = pick(random, others);
    // Not a false step: every right-triangle step claims its right angle,
    // and the law of cosines at that (checked) 90° angle, cos c = cos a cos b
    // + sin a sin b cos 90°, is the right-triangle rule. The kernel proves
    // such a step, as it should (see LawOfCosinesAtAClaimedRightAngle).
    if (original == "right-triangle" && changed == "law-of-cosines") return std::nullopt;
  } else {
    changed = mutate(original, random, oracle.names)->text;
    if (equivalent(oracle, oracle.parse(original), oracle.parse(changed), changed)) {
      return std::nullopt;
    }
  }
  return StepMutation{step.substr(0, line.start) + changed + step.substr(line.end),
                      original + " -> " + changed};
}

TEST(HardeningSoundness, NoFalseStepOfThePapersDerivationIsProved) {
  const std::string path = source_path("derivations/tewinkel-1963-spherical.toml");
  const StepFile file = split_steps(read_text(path));
  ASSERT_EQ(file.steps.size(), 9u);
  Random random(1963);
  Oracle oracle({"omega", "phi", "kappa"});
  kernel::CheckOptions options;
  int false_steps = 0;
  std::vector<std::string> for_the_command_line;
  for (int i = 0; i < step_cases; ++i) {
    const std::string& step = pick(random, file.steps);
    const auto m = mutate_step(step, random, oracle);
    if (!m) continue;
    ++false_steps;
    const std::string text = file.preamble + m->step;
    std::shared_ptr<const derivation::Derivation> model;
    try {
      model = std::make_shared<const derivation::Derivation>(
          derivation::load_text(text, "mutated.toml"));
    } catch (const derivation::LoadError& e) {
      ADD_FAILURE() << "a mutation that should load does not: " << m->what << "\n" << e.what();
      continue;
    }
    const kernel::CheckedDerivation checked = kernel::check(model, options);
    ASSERT_EQ(checked.steps().size(), 1u);
    EXPECT_NE(checked.steps()[0].verdict(), kernel::Verdict::proved)
        << "PROVED a false step (" << checked.steps()[0].id() << "): " << m->what;
    EXPECT_NE(checked.verdict(), kernel::Verdict::proved) << m->what;
    if (for_the_command_line.size() < 3) for_the_command_line.push_back(text);
  }
  EXPECT_GT(false_steps, step_cases / 2);
  RecordProperty("false_steps", false_steps);

  const std::string dir = make_temp_dir();
  for (std::size_t i = 0; i < for_the_command_line.size(); ++i) {
    const std::string mutated = dir + "/mutated-" + std::to_string(i) + ".toml";
    std::ofstream(mutated, std::ios::binary) << for_the_command_line[i];
    const RunResult r = run_derivcheck({"verify", mutated});
    EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
    EXPECT_EQ(r.out.find(": PROVED\n"), std::string::npos) << r.out;
  }
  std::filesystem::remove_all(dir);
}

// The one rule swap that keeps a step true: the law of cosines used at the
// right angle a right-triangle step claims. The kernel proves it, and only
// because of the checked angle: the same swap with a wrong angle claimed
// (60 degrees) is refuted.
TEST(HardeningSoundness, LawOfCosinesAtAClaimedRightAngle) {
  const std::string path = source_path("derivations/tewinkel-1963-spherical.toml");
  const StepFile file = split_steps(read_text(path));
  const auto a11 = std::find_if(file.steps.begin(), file.steps.end(), [](const std::string& s) {
    return s.rfind("[[steps]]\nid = \"a11\"\n", 0) == 0;
  });
  ASSERT_NE(a11, file.steps.end());
  const auto replaced = [](std::string text, const std::string& from, const std::string& to) {
    const std::size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) text.replace(at, from.size(), to);
    return text;
  };
  const auto verdict_of = [&](const std::string& step) {
    const auto model = std::make_shared<const derivation::Derivation>(
        derivation::load_text(file.preamble + step, "swapped.toml"));
    const kernel::CheckedDerivation checked = kernel::check(model, kernel::CheckOptions{});
    EXPECT_EQ(checked.steps().size(), 1u);
    return checked.steps().at(0).verdict();
  };
  const std::string swapped =
      replaced(*a11, "rule = \"right-triangle\"", "rule = \"law-of-cosines\"");
  EXPECT_EQ(verdict_of(swapped), kernel::Verdict::proved);
  const std::string wrong_angle = replaced(swapped, "right-angle = [\"x\", \"x*'\", \"x*\"]",
                                           "angle = [\"x\", \"x*'\", \"x*\"]\nvalue = '60deg'");
  EXPECT_EQ(verdict_of(wrong_angle), kernel::Verdict::refuted);
}

}  // namespace
}  // namespace dc::test
