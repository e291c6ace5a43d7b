// Undefined is not proved: an identity with a side that divides by an
// expression equal to 0 for every value of its symbols (sin²x + cos²x - 1,
// written in many forms) has no value anywhere, so `derivcheck prove` must
// never answer PROVED for it, however the zero divisor cancels on paper
// (E*D/D, E + D/D - 1, E + 1/D - 1/D, E/D*D, D/D). Run through the command
// line, so it tests what a user gets (issue 13).

#include <algorithm>
#include <cstddef>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "support/test_support.hpp"

namespace dc::test {
namespace {

// Fewer cases where every allocation is checked; the same generator.
#if defined(__SANITIZE_ADDRESS__) || !defined(NDEBUG)
constexpr int property_cases = 40;
#else
constexpr int property_cases = 200;
#endif

// A rational-linear angle in x, y, z plus a multiple of 15 degrees, in
// parentheses: "(2*x/3 - y + 45deg)".
std::string random_angle(Random& random) {
  const std::vector<std::string> forms{"{}", "2*{}", "-{}", "{}/2", "{}/3", "3*{}", "2*{}/3"};
  std::string angle;
  const int symbols = uniform(random, 1, 2);
  std::vector<std::string> names{"x", "y", "z"};
  std::shuffle(names.begin(), names.end(), random);
  for (int i = 0; i < symbols; ++i) {
    std::string term = pick(random, forms);
    term.replace(term.find("{}"), 2, names[static_cast<std::size_t>(i)]);
    if (!angle.empty()) angle += term[0] == '-' ? " - " + term.substr(1) : " + " + term;
    if (angle.empty()) angle = term;
  }
  const int k = uniform(random, -6, 6);
  if (k != 0) angle += (k > 0 ? " + " : " - ") + std::to_string(15 * std::abs(k)) + "deg";
  return "(" + angle + ")";
}

// A sum of signed terms that is 0 for every value of the angles.
using Terms = std::vector<std::string>;

Terms identically_zero_terms(Random& random) {
  const std::string A = random_angle(random), B = random_angle(random);
  const std::string sa = "sin" + A, ca = "cos" + A, sb = "sin" + B, cb = "cos" + B;
  switch (uniform(random, 0, 10)) {
    case 0:
      return {"+" + sa + "^2", "+" + ca + "^2", "-1"};
    case 1:
      return {"+cos(2*" + A + ")", "-" + ca + "^2", "+" + sa + "^2"};
    case 2:
      return {"+sin(" + A + " + " + B + ")", "-" + sa + "*" + cb, "-" + ca + "*" + sb};
    case 3:
      return {"+cos(" + A + " - " + B + ")", "-" + ca + "*" + cb, "-" + sa + "*" + sb};
    case 4:
      return {"+2*" + sa + "*" + ca, "-sin(2*" + A + ")"};
    case 5:
      return {"+tan" + A + "*" + ca, "-" + sa};
    case 6:
      return {"+(" + sa + " + " + ca + ")^2", "-1", "-sin(2*" + A + ")"};
    case 7:
      return {"+cos(" + A + " - 90deg)", "-" + sa};
    case 8:
      return {"+sin(3*" + A + ")", "-3*" + sa, "+4*" + sa + "^3"};
    case 9:
      return {"+(1 - cos(2*" + A + "))/2", "-" + sa + "^2"};
    default:
      return {"+" + ca + "^2", "-1/2", "-cos(2*" + A + ")/2"};
  }
}

// The terms in a random order, all negated or scaled by a constant at times:
// the same zero written another way.
std::string identically_zero(Random& random) {
  Terms terms = identically_zero_terms(random);
  std::shuffle(terms.begin(), terms.end(), random);
  const bool negated = uniform(random, 0, 3) == 0;
  std::string sum;
  for (const std::string& t : terms) {
    const bool plus = (t[0] == '+') != negated;
    if (sum.empty()) {
      sum = (plus ? "" : "-") + t.substr(1);
    } else {
      sum += (plus ? " + " : " - ") + t.substr(1);
    }
  }
  switch (uniform(random, 0, 3)) {
    case 0:
      return std::to_string(uniform(random, 2, 7)) + "*(" + sum + ")";
    case 1:
      return "(" + sum + ")/" + std::to_string(uniform(random, 2, 7));
    default:
      return sum;
  }
}

// A random trig polynomial, maybe with a nonzero divisor.
std::string random_expression(Random& random) {
  std::string e;
  const int terms = uniform(random, 1, 3);
  for (int i = 0; i < terms; ++i) {
    if (i > 0) e += uniform(random, 0, 1) == 0 ? " + " : " - ";
    const int coefficient = uniform(random, 1, 5);
    if (coefficient > 1) e += std::to_string(coefficient) + "*";
    e += pick(random, std::vector<std::string>{"sin", "cos"}) + random_angle(random);
    if (uniform(random, 0, 2) == 0) e += "^" + std::to_string(uniform(random, 2, 3));
    if (uniform(random, 0, 3) == 0) e += "*tan" + random_angle(random);
    if (uniform(random, 0, 4) == 0) e += "/(2 + cos" + random_angle(random) + ")";
  }
  return e;
}

struct Identity {
  std::string lhs, rhs;
};

// One side of `e = e` rewritten with the zero divisor D so that it cancels
// on paper but has no value anywhere.
Identity with_zero_divisor(Random& random) {
  const std::string e = random_expression(random);
  const std::string d = "(" + identically_zero(random) + ")";
  std::string side;
  std::string other = e;
  switch (uniform(random, 0, 7)) {
    case 0:
      side = "(" + e + ")*" + d + "/" + d;
      break;
    case 1:
      side = "((" + e + ")*" + d + ")/" + d;
      break;
    case 2:
      side = e + " + " + d + "/" + d + " - 1";
      break;
    case 3:
      side = e + " + 1/" + d + " - 1/" + d;
      break;
    case 4:
      side = "(" + e + ")/" + d + "*" + d;
      break;
    case 5:
      side = "(" + e + ")*" + d + "^2/" + d + "^2";
      break;
    case 6:
      side = d + "/" + d;
      other = pick(random, std::vector<std::string>{"1", "0", "5", e});
      break;
    default:
      side = "(" + e + ")/" + d;
      other = side;  // the same undefined text on both sides
      break;
  }
  if (uniform(random, 0, 1) == 0) return {side, other};
  return {other, side};
}

std::string first_line(const std::string& text) { return text.substr(0, text.find('\n')); }

// The generator's premise: each zero divisor really is 0 everywhere, as the
// decider itself proves (were one not, PROVED would be a right answer).
TEST(HardeningUndefinedDivisor, TheZeroDivisorsAreZero) {
  Random random(2026);
  for (int i = 0; i < 12; ++i) {
    const std::string d = identically_zero(random);
    const RunResult r = run_derivcheck({"prove", d, "0"});
    EXPECT_EQ(r.exit_code, 0) << d << "\n" << r.out << r.err;
    EXPECT_EQ(first_line(r.out).rfind("PROVED", 0), 0u) << d << "\n" << r.out;
  }
}

TEST(HardeningUndefinedDivisor, AnIdentityThatDividesByZeroEverywhereIsNeverProved) {
  int proved = 0;
  for (const unsigned seed : {13u, 1963u, 20261218u, 7u}) {
    Random random(seed);
    for (int i = 0; i < property_cases / 4; ++i) {
      const Identity id = with_zero_divisor(random);
      const RunResult r = run_derivcheck({"prove", id.lhs, id.rhs});
      const bool is_proved = first_line(r.out).rfind("PROVED", 0) == 0;
      proved += is_proved ? 1 : 0;
      // The first line only: the normal forms after it can be pages long.
      EXPECT_FALSE(is_proved) << "seed " << seed << ": " << first_line(r.out);
      EXPECT_EQ(r.exit_code, 1) << first_line(r.out) << r.err;
    }
  }
  RecordProperty("proved", proved);
}

}  // namespace
}  // namespace dc::test
