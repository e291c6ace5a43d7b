// Every limit on untrusted input, at, just under and just over it: the
// parser's (depth, literal digits, exponent, expression bytes, computed
// digits), the loader's (file bytes, nesting, errors) and the proof work
// budget (per proof, per derivation file, and the optional time limit), in
// process and through the command line. Over a limit is a
// positioned error and exit 65, or UNPROVED with the reason for proof work;
// never a signal, a hang or running out of memory.

#include <algorithm>
#include <cstddef>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "derivation/loader.hpp"
#include "expr/parser.hpp"
#include "kernel/check.hpp"
#include "report/claim_message.hpp"
#include "support/test_support.hpp"
#include "trig/decide.hpp"

namespace dc::test {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;

std::string repeat(const std::string& text, std::size_t count) {
  std::string out;
  out.reserve(text.size() * count);
  for (std::size_t i = 0; i < count; ++i) out += text;
  return out;
}

// The parser's error for `text` as "line:column: message", or "no error".
std::string error_of(const std::string& text, const expr::Limits& limits = {}) {
  expr::SymbolTable symbols;
  try {
    (void)expr::parse_expression(text, symbols, limits);
  } catch (const expr::SourceError& e) {
    return std::to_string(e.position().line) + ":" + std::to_string(e.position().column) + ": " +
           e.what();
  }
  return "no error";
}

std::string nested_parentheses(std::size_t n) { return repeat("(", n) + "x" + repeat(")", n); }
std::string nested_sines(std::size_t n) { return repeat("sin(", n) + "x" + repeat(")", n); }

// The golden test's two-step derivation. Its first result is 'sin(phi)';
// the expression starts at column 11, after the quote.
std::string small_derivation() {
  return read_text(source_path("tests/golden/small-derivation.toml"));
}

const std::string first_result = "result = 'sin(phi)'";

// The line of the first result in the golden file (the file may change).
std::string first_result_line() {
  const std::string text = small_derivation();
  const std::size_t at = text.find(first_result);
  EXPECT_NE(at, std::string::npos);
  return std::to_string(
      std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(at), '\n') + 1);
}

std::string with_first_result(const std::string& expression) {
  std::string text = small_derivation();
  text.replace(text.find(first_result), first_result.size(), "result = '" + expression + "'");
  return text;
}

// ------------------------------------------------------------------ depth

TEST(HardeningLimits, DepthOfParenthesesFunctionsPowersAndSigns) {
  expr::Limits limits;
  limits.max_depth = 20;
  const std::string over = "expression nested deeper than 20 levels (raise it with --max-depth)";
  EXPECT_EQ(error_of(nested_parentheses(19), limits), "no error");
  EXPECT_EQ(error_of(nested_parentheses(20), limits), "no error");
  EXPECT_EQ(error_of(nested_parentheses(21), limits), "1:21: " + over);
  EXPECT_EQ(error_of(nested_sines(20), limits), "no error");
  // A function call is a level; the error points at its name (column 81).
  EXPECT_EQ(error_of(nested_sines(21), limits), "1:81: " + over);
  EXPECT_EQ(error_of(repeat("x^", 20) + "x", limits), "no error");
  EXPECT_EQ(error_of(repeat("x^", 21) + "x", limits), "1:42: " + over);
  EXPECT_EQ(error_of(repeat("-", 20) + "x", limits), "no error");
  EXPECT_EQ(error_of(repeat("-", 21) + "x", limits), "1:21: " + over);
}

TEST(HardeningLimits, DepthFarOverTheDefaultIsAnErrorNotAStackOverflow) {
  const std::string over = "expression nested deeper than 256 levels (raise it with --max-depth)";
  EXPECT_EQ(error_of(nested_sines(256)), "no error");
  EXPECT_EQ(error_of(nested_sines(100000)), "1:1025: " + over);
  EXPECT_EQ(error_of(repeat("x^", 100000) + "x"), "1:514: " + over);
  EXPECT_EQ(error_of(repeat("+", 100000) + "x"), "1:257: " + over);
}

TEST(HardeningLimits, DepthThroughTheCommandLine) {
  const RunResult at = run_derivcheck({"prove", nested_parentheses(256), "x"});
  EXPECT_EQ(at.exit_code, 0) << at.err;
  const RunResult over = run_derivcheck({"prove", nested_parentheses(257), "x"});
  EXPECT_EQ(over.exit_code, 65);
  EXPECT_EQ(over.err,
            "<lhs>:1:257: error: expression nested deeper than 256 levels (raise it with "
            "--max-depth)\n");
  EXPECT_EQ(run_derivcheck({"prove", "--max-depth", "257", nested_parentheses(257), "x"}).exit_code,
            0);
}

// ------------------------------------------------------------------ literals

TEST(HardeningLimits, LiteralDigitsCountBothSidesOfTheDecimalPoint) {
  expr::Limits limits;
  limits.max_literal_digits = 10;
  EXPECT_EQ(error_of("123456789", limits), "no error");
  EXPECT_EQ(error_of("1234567890", limits), "no error");
  EXPECT_EQ(error_of("12345.67890", limits), "no error");
  EXPECT_EQ(error_of("x + 12345678901", limits),
            "1:5: number literal has 11 digits, over the limit of 10 (raise it with "
            "--max-literal-digits)");
  EXPECT_EQ(error_of("12345.678901", limits),
            "1:1: number literal has 11 digits, over the limit of 10 (raise it with "
            "--max-literal-digits)");
}

TEST(HardeningLimits, LiteralDigitsThroughTheCommandLine) {
  EXPECT_EQ(run_derivcheck({"prove", repeat("7", 1000), repeat("7", 1000)}).exit_code, 0);
  const RunResult over = run_derivcheck({"prove", "x", repeat("7", 1001)});
  EXPECT_EQ(over.exit_code, 65);
  EXPECT_EQ(over.err,
            "<rhs>:1:1: error: number literal has 1001 digits, over the limit of 1000 (raise it "
            "with --max-literal-digits)\n");
  EXPECT_EQ(
      run_derivcheck({"prove", "--max-literal-digits", "1001", repeat("7", 1001), "7"}).exit_code,
      1);
}

// ------------------------------------------------------------------ exponents

TEST(HardeningLimits, ExponentAsWritten) {
  EXPECT_EQ(error_of("x^9999"), "no error");
  EXPECT_EQ(error_of("x^10000"), "no error");
  EXPECT_EQ(error_of("x^-10000"), "no error");
  EXPECT_EQ(error_of("x^10001"),
            "1:3: exponent 10001 is larger than the limit of 10000 (raise it with --max-exponent)");
  EXPECT_EQ(error_of("x^-10001"),
            "1:3: exponent -10001 is larger than the limit of 10000 (raise it with "
            "--max-exponent)");
  EXPECT_EQ(error_of("x^(20001/2)"),
            "1:3: exponent 20001/2 is larger than the limit of 10000 (raise it with "
            "--max-exponent)");
}

// GiNaC merges (x^a)^n into x^(a*n) and x^a*x^b into x^(a+b); the merged
// exponent is as much the expression's as a written one (and is how it is
// printed, so the printed form would not parse back).
TEST(HardeningLimits, ExponentMergedByPowersAndProducts) {
  EXPECT_EQ(error_of("(x^100)^100"), "no error");
  EXPECT_EQ(error_of("(x^100)^101"),
            "1:8: this power makes the exponent 10100, larger than the limit of 10000 (raise it "
            "with --max-exponent)");
  EXPECT_EQ(error_of("x^5000*x^5000"), "no error");
  EXPECT_EQ(error_of("x^5000*x^5001"),
            "1:1: the powers of this product combine to the exponent 10001, larger than the limit "
            "of 10000 (raise it with --max-exponent)");
  EXPECT_EQ(error_of("1 + pi*" + repeat("pi*", 9998) + "pi"), "no error");
  EXPECT_EQ(error_of("1 + pi*" + repeat("pi*", 9999) + "pi"),
            "1:5: the powers of this product combine to the exponent 10001, larger than the limit "
            "of 10000 (raise it with --max-exponent)");
  EXPECT_EQ(error_of("(2*x^5000)^3"),
            "1:11: this power makes the exponent 15000, larger than the limit of 10000 (raise it "
            "with --max-exponent)");
}

TEST(HardeningLimits, ExponentThroughTheCommandLine) {
  EXPECT_EQ(run_derivcheck({"prove", "x^5000*x^5000", "x^10000"}).exit_code, 0);
  const RunResult over = run_derivcheck({"prove", "x^5000*x^5001", "x^10001"});
  EXPECT_EQ(over.exit_code, 65);
  EXPECT_THAT(over.err, HasSubstr("<lhs>:1:1: error: the powers of this product combine to the "
                                  "exponent 10001"));
  EXPECT_EQ(run_derivcheck({"prove", "2^(2^30)", "x"}).exit_code, 65);
}

// ------------------------------------------------------------------ size

TEST(HardeningLimits, ExpressionBytesAtTheDefaultOfOneMebibyte) {
  const std::size_t limit = std::size_t{1} << 20;
  EXPECT_EQ(error_of("x" + std::string(limit - 2, ' ')), "no error");
  EXPECT_EQ(error_of("x" + std::string(limit - 1, ' ')), "no error");
  EXPECT_EQ(error_of("x" + std::string(limit, ' ')),
            "1:1: expression is 1048577 bytes, over the limit of 1048576 (raise it with "
            "--max-expression-bytes)");
}

TEST(HardeningLimits, ExpressionBytesThroughTheCommandLine) {
  const std::string sum = "x" + repeat(" + x", 24);  // 97 bytes
  ASSERT_EQ(sum.size(), 97u);
  EXPECT_EQ(run_derivcheck({"prove", "--max-expression-bytes", "98", sum, "25*x"}).exit_code, 0);
  EXPECT_EQ(run_derivcheck({"prove", "--max-expression-bytes", "97", sum, "25*x"}).exit_code, 0);
  const RunResult over = run_derivcheck({"prove", "--max-expression-bytes", "96", sum, "25*x"});
  EXPECT_EQ(over.exit_code, 65);
  EXPECT_EQ(over.err,
            "<lhs>:1:1: error: expression is 97 bytes, over the limit of 96 (raise it with "
            "--max-expression-bytes)\n");
}

// A million terms that GiNaC would combine one by one in quadratic time are
// parsed at once; the test's timeout is the assertion.
TEST(HardeningLimits, LongSumsAndProductsOfDistinctTermsParseInLinearTime) {
  std::string sum = "x0";
  std::string product = "x0";
  for (int i = 1; i < 60000; ++i) {
    sum += "+x" + std::to_string(i);
    product += "*x" + std::to_string(i);
  }
  expr::SymbolTable symbols;
  EXPECT_EQ(expr::parse_expression(sum, symbols).nops(), 60000u);
  EXPECT_EQ(expr::parse_expression(product, symbols).nops(), 60000u);
  EXPECT_TRUE(expr::parse_expression(sum + "-(" + sum + ")", symbols).is_zero());
}

// ------------------------------------------------------------------ computed numbers

TEST(HardeningLimits, DigitsOfAComputedPower) {
  // 10^999 has 1000 digits: to the 100th power, 100,000 (the limit).
  EXPECT_EQ(error_of("(10^999)^100"), "no error");
  EXPECT_EQ(error_of("(10^999)^101"),
            "1:9: this power makes a number of about 101000 digits, over the limit of 100000 "
            "(raise it with --max-number-digits)");
  // The same power against limits just over, at and just under its 100,000.
  expr::Limits limits;
  limits.max_number_digits = 100001;
  EXPECT_EQ(error_of("(10^999)^100", limits), "no error");
  limits.max_number_digits = 100000;
  EXPECT_EQ(error_of("(10^999)^100", limits), "no error");
  limits.max_number_digits = 99999;
  EXPECT_EQ(error_of("(10^999)^100", limits),
            "1:9: this power makes a number of about 100000 digits, over the limit of 99999 "
            "(raise it with --max-number-digits)");
  // A small base counts the digits it has: 7 has one, so 7^100 (85 digits)
  // is taken for 100, not twice as many.
  limits.max_number_digits = 100;
  EXPECT_EQ(error_of("7^100", limits), "no error");
  EXPECT_THAT(error_of("7^101", limits), HasSubstr("about 101 digits"));
}

// A product or sum of numbers each under the limit must not compute one
// over it either: twelve 9^10000 multiply to 114,510 digits, and a sum of
// fractions has the product of their denominators.
TEST(HardeningLimits, DigitsOfComputedProductsAndSums) {
  expr::Limits limits;
  limits.max_number_digits = 100;
  EXPECT_EQ(error_of("9^40*9^40", limits), "no error");
  EXPECT_EQ(error_of("9^40*9^40*9^40", limits),
            "1:10: this product may make a number of 118 digits, over the limit of 100 (raise it "
            "with --max-number-digits)");
  EXPECT_EQ(error_of("x/7^20 + x/11^20", limits), "no error");
  EXPECT_EQ(error_of("x/7^20 + x/11^20 + x/13^20", limits),
            "1:18: this sum may make a number of 128 digits, over the limit of 100 (raise it with "
            "--max-number-digits)");
  EXPECT_EQ(error_of("1 + 2 + 3 + 4 + 5 + 6 + 7 + 8 + 9 + 10", limits), "no error");
  EXPECT_THAT(error_of(repeat("9^10000*", 11) + "9^10000"),
              HasSubstr("this product may make a number of"));
  EXPECT_THAT(error_of("sqrt(10^999)" + repeat("*sqrt(10^999)", 200)),
              HasSubstr("this product may make a number of"));
}

// 45,000 fractions x/n, n odd from 10007: under the expression limit, but
// their common denominator (the product of theirs) would have about 200,000
// digits. The sum is refused as soon as its bound on that passes the limit,
// part of the way in, before GiNaC adds up the fractions gathered so far
// (the test's timeout is the assertion that this is fast).
TEST(HardeningLimits, ManyFractionsAreRefusedFast) {
  std::string sum = "x/10007";
  for (int p = 10009; p < 100000; p += 2) sum += "+x/" + std::to_string(p);
  ASSERT_LT(sum.size(), expr::Limits{}.max_expression_bytes);
  const std::string error = error_of(sum);
  EXPECT_THAT(error, HasSubstr("this sum may make a number of"));
  // Refused part of the way through, not at the end.
  const std::size_t column = std::stoul(error.substr(error.find(':') + 1));
  EXPECT_LT(column, sum.size() / 2) << error;
}

TEST(HardeningLimits, ComputedDigitsThroughTheCommandLine) {
  // 9^10000 has 9,543 digits: ten of them (95,430) are under the limit of
  // 100,000 and eleven over, so the error is at the '*' before the eleventh,
  // the tenth '*' (each "9^10000*" is 8 columns).
  const RunResult over = run_derivcheck({"prove", repeat("9^10000*", 11) + "9^10000", "x"});
  EXPECT_EQ(over.exit_code, 65);
  EXPECT_EQ(
      over.err.rfind(
          "<lhs>:1:" + std::to_string(10 * 8) + ": error: this product may make a number of", 0),
      0u)
      << over.err;
  EXPECT_EQ(run_derivcheck({"prove", "--max-number-digits", "200000",
                            repeat("9^10000*", 11) + "9^10000", "9^120000"})
                .exit_code,
            65);  // 9^120000: the exponent is over its own limit
  EXPECT_EQ(run_derivcheck({"prove", "--max-number-digits", "200000", "--max-exponent", "120000",
                            repeat("9^10000*", 11) + "9^10000", "9^120000"})
                .exit_code,
            0);
}

// ------------------------------------------------------------------ files

TEST(HardeningLimits, FileBytesThroughTheCommandLine) {
  const TempDir dir;
  const std::string text = small_derivation();
  const std::string path = dir.file("small.toml", text);
  const std::string size = std::to_string(text.size());
  const RunResult below =
      run_derivcheck({"verify", "--max-file-bytes", std::to_string(text.size() + 1), path});
  EXPECT_EQ(below.exit_code, 0) << below.err;
  const RunResult at = run_derivcheck({"verify", "--max-file-bytes", size, path});
  EXPECT_EQ(at.exit_code, 0) << at.err;
  const RunResult under =
      run_derivcheck({"verify", "--max-file-bytes", std::to_string(text.size() - 1), path});
  EXPECT_EQ(under.exit_code, 65);
  EXPECT_EQ(under.err, path + ":1:1: error: the file is " + size + " bytes, over the limit of " +
                           std::to_string(text.size() - 1) +
                           " bytes (raise it with --max-file-bytes)\n");
}

TEST(HardeningLimits, FileBytesDefaultIsFourMebibytes) {
  const TempDir dir;
  // Comments fill the file to exactly the limit: it is read (and loads).
  std::string text = small_derivation();
  const std::size_t limit = std::size_t{4} << 20;
  text += "#" + std::string(limit - text.size() - 2, 'c') + "\n";
  ASSERT_EQ(text.size(), limit);
  EXPECT_EQ(run_derivcheck({"verify", dir.file("at.toml", text)}).exit_code, 0);
  const std::string over = dir.file("over.toml", text + "\n");
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"verify", over},
        std::vector<std::string>{"report", "--no-pdf", "--out", dir.path() + "/report", over}}) {
    const RunResult r = run_derivcheck(args);
    EXPECT_EQ(r.exit_code, 65) << args[0];
    EXPECT_THAT(r.err, HasSubstr(over + ":1:1: error: the file is 4194305 bytes, over the limit "
                                        "of 4194304 bytes (raise it with --max-file-bytes)"));
  }
  EXPECT_FALSE(std::filesystem::exists(dir.path() + "/report"));
}

// An expression in a file obeys the expression limits, and its error points
// into the file.
TEST(HardeningLimits, ExpressionLimitsInsideADerivationFile) {
  const TempDir dir;
  const std::string line = first_result_line();
  // phi, a declared angle, in 257 parentheses: column 11 + 256 is the 257th.
  const std::string deep_phi = repeat("(", 257) + "phi" + repeat(")", 257);
  const std::string deep = dir.file("deep.toml", with_first_result(deep_phi));
  const RunResult r = run_derivcheck({"verify", deep});
  EXPECT_EQ(r.exit_code, 65);
  EXPECT_EQ(r.err, deep + ":" + line +
                       ":267: error: expression nested deeper than 256 levels (raise it "
                       "with --max-depth)\n");
  // Allowed one level deeper, it loads, and the step (phi for sin(phi)) is
  // refuted.
  const RunResult allowed = run_derivcheck({"verify", "--max-depth", "257", deep});
  EXPECT_EQ(allowed.exit_code, 1) << allowed.err;
  EXPECT_THAT(allowed.out, HasSubstr("REFUTED"));

  const std::string big = dir.file("big.toml", with_first_result("x" + std::string(1u << 20, ' ')));
  const RunResult b = run_derivcheck({"verify", big});
  EXPECT_EQ(b.exit_code, 65);
  EXPECT_EQ(b.err, big + ":" + line +
                       ":11: error: expression is 1048577 bytes, over the limit of 1048576 "
                       "(raise it with --max-expression-bytes)\n");
}

// toml++ recurses per level: the loader bounds dotted keys (16 parts) and
// arrays and inline tables (64 levels) before it parses.
TEST(HardeningLimits, TomlNesting) {
  const auto errors_of = [](const std::string& text) {
    try {
      (void)derivation::load_text(text, "t.toml");
    } catch (const derivation::LoadError& e) {
      return e.lines();
    }
    return std::vector<std::string>{};
  };
  const auto dotted = [](std::size_t parts) { return repeat("a.", parts - 1) + "a = 1\n"; };
  EXPECT_THAT(errors_of(dotted(15))[0], HasSubstr("the file has no"));
  EXPECT_THAT(errors_of(dotted(16))[0], HasSubstr("the file has no"));
  EXPECT_THAT(errors_of(dotted(17)),
              ElementsAre("t.toml:1:32: error: a dotted key of more than 16 parts"));
  const auto arrays = [](std::size_t depth) {
    return "a = " + repeat("[", depth) + repeat("]", depth) + "\n";
  };
  EXPECT_THAT(errors_of(arrays(63))[0], HasSubstr("the file has no"));
  EXPECT_THAT(errors_of(arrays(64))[0], HasSubstr("the file has no"));
  EXPECT_THAT(errors_of(arrays(65)),
              ElementsAre("t.toml:1:69: error: arrays and inline tables nested deeper than 64 "
                          "levels"));
}

TEST(HardeningLimits, SchemaErrorsAreCappedAtAHundredLines) {
  const auto lines_of = [](std::size_t unknown_keys) {
    std::string text = small_derivation();
    for (std::size_t i = 0; i < unknown_keys; ++i)
      text += "[angles.omega" + std::to_string(i) + "]\n";
    try {
      (void)derivation::load_text(text, "t.toml");
    } catch (const derivation::LoadError& e) {
      return e.lines();
    }
    return std::vector<std::string>{};
  };
  // Each empty angle table is one error (no 'tex') and another (no 'domain').
  EXPECT_EQ(lines_of(49).size(), 98u);
  EXPECT_EQ(lines_of(50).size(), 100u);
  const std::vector<std::string> over = lines_of(51);
  ASSERT_EQ(over.size(), 101u);
  EXPECT_THAT(over.back(), HasSubstr("too many errors: 2 more not shown"));
}

// ------------------------------------------------------------------ proof work

// The least budget that proves an identity proves it; one unit less is
// UNPROVED, saying which budget ran out.
TEST(HardeningLimits, WorkBudgetAtAndUnderWhatAProofNeeds) {
  const std::string lhs = "sin(3*x)^2";
  const std::string rhs = "(1 - cos(6*x))/2";
  expr::SymbolTable symbols;
  // As written, like the command line: the modular check is charged too.
  const expr::Parsed l = expr::parse_written(lhs, symbols);
  const expr::Parsed r = expr::parse_written(rhs, symbols);
  const auto proved_with = [&](std::uint64_t units) {
    trig::DecideOptions options;
    options.work_units = units;
    return trig::IdentityDecider(options).decide(l, r).proved();
  };
  std::uint64_t low = 1, high = trig::Budget::default_units;
  ASSERT_TRUE(proved_with(high));
  ASSERT_FALSE(proved_with(low));
  while (high - low > 1) {
    const std::uint64_t middle = low + (high - low) / 2;
    (proved_with(middle) ? high : low) = middle;
  }
  const std::string needed = std::to_string(high);
  EXPECT_EQ(run_derivcheck({"prove", "--max-work", std::to_string(high + 1), lhs, rhs}).exit_code,
            0);
  EXPECT_EQ(run_derivcheck({"prove", "--max-work", needed, lhs, rhs}).exit_code, 0);
  const std::string under = std::to_string(high - 1);
  const RunResult r2 = run_derivcheck({"prove", "--max-work", under, lhs, rhs});
  EXPECT_EQ(r2.exit_code, 1);
  EXPECT_THAT(r2.out, HasSubstr("UNPROVED"));
  EXPECT_THAT(r2.out, HasSubstr("work budget of " + under + " units exceeded"));
  EXPECT_THAT(r2.out, HasSubstr("(raise it with --max-work)"));
}

// A step whose proof needs more than the budget is UNPROVED with the reason
// (exit 1), not a hang and not a bad-input error.
// The heavy result is sin(phi) written so that GiNaC cannot cancel it: its
// proof expands two 60th powers (about 570,000 units today). The same budget
// proves the file as it is, so it is the heavy step that runs out; the
// default budget proves the heavy one too.
TEST(HardeningLimits, WorkBudgetInAFileIsUnprovedWithTheReason) {
  const TempDir dir;
  const std::string golden = dir.file("golden.toml", small_derivation());
  EXPECT_EQ(run_derivcheck({"verify", "--max-work", "100000", golden}).exit_code, 0);
  const std::string heavy =
      dir.file("heavy.toml",
               with_first_result("sin(phi) + (cos(2*phi) + cos(omega))^60 - (2*cos(phi)^2 - 1 + "
                                 "cos(omega))^60"));
  const RunResult r = run_derivcheck({"verify", "--max-work", "100000", heavy});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_THAT(r.out, HasSubstr("UNPROVED"));
  EXPECT_THAT(r.out, HasSubstr("work budget of 100000 units exceeded"));
  EXPECT_EQ(r.err, "");
  const RunResult proved = run_derivcheck({"verify", heavy});
  EXPECT_EQ(proved.exit_code, 0) << proved.out << proved.err;
}

// ------------------------------------------------------- proof work per file

// The heavy step of the test above, as a file.
std::string heavy_derivation() {
  return with_first_result(
      "sin(phi) + (cos(2*phi) + cos(omega))^60 - (2*cos(phi)^2 - 1 + cos(omega))^60");
}

std::uint64_t work_units_of(const std::string& file) {
  const RunResult r = run_derivcheck({"verify", "--format", "json", file});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return nlohmann::json::parse(r.out).at("derivations").at(0).at("work_units").get<std::uint64_t>();
}

// What a file's proofs need in total is deterministic and reported in the
// JSON; the total budget at it or over proves the file, one unit under it
// leaves a claim UNPROVED saying that the file's total ran out.
TEST(HardeningLimits, TotalWorkAtJustUnderAndOverWhatTheFileNeeds) {
  const TempDir dir;
  const std::string golden = dir.file("golden.toml", small_derivation());
  const std::uint64_t needed = work_units_of(golden);
  ASSERT_GT(needed, 1U);
  EXPECT_EQ(work_units_of(golden), needed);
  EXPECT_EQ(
      run_derivcheck({"verify", "--max-total-work", std::to_string(needed + 1), golden}).exit_code,
      0);
  EXPECT_EQ(
      run_derivcheck({"verify", "--max-total-work", std::to_string(needed), golden}).exit_code, 0);
  const std::string under = std::to_string(needed - 1);
  const RunResult r = run_derivcheck({"verify", "--max-total-work", under, golden});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_THAT(r.out, HasSubstr("UNPROVED"));
  EXPECT_THAT(r.out, HasSubstr("total work budget of " + under +
                               " units for this derivation file exceeded by"));
  EXPECT_THAT(r.out, HasSubstr("(raise it with --max-total-work)"));
  EXPECT_EQ(r.err, "");
}

// The total binds even when each proof is within --max-work: the heavy step
// is UNPROVED, and the claims checked after the total ran out are not PROVED.
TEST(HardeningLimits, TotalWorkBindsAcrossProofsEachWithinItsOwnBudget) {
  const TempDir dir;
  const std::string heavy = dir.file("heavy.toml", heavy_derivation());
  const RunResult r =
      run_derivcheck({"verify", "--format", "json", "--max-total-work", "200000", heavy});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  const auto json = nlohmann::json::parse(r.out);
  const auto& d = json.at("derivations").at(0);
  EXPECT_LE(d.at("work_units").get<std::uint64_t>(), 200000U);
  EXPECT_EQ(d.at("steps").at(0).at("verdict"), "UNPROVED");
  EXPECT_THAT(r.out, HasSubstr("total work budget of 200000 units"));
  EXPECT_EQ(json.at("verdict"), "UNPROVED");
}

// The total is per file: two files each within it both prove.
TEST(HardeningLimits, TotalWorkIsCountedPerFile) {
  const TempDir dir;
  const std::string one = dir.file("one.toml", small_derivation());
  const std::string two = dir.file("two.toml", small_derivation());
  const std::string total = std::to_string(work_units_of(one));
  const RunResult r = run_derivcheck({"verify", "--max-total-work", total, one, two});
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
}

TEST(HardeningLimits, TotalWorkInProcessStopsAtTheFirstProofOverIt) {
  auto model = std::make_shared<derivation::Derivation>(
      derivation::load_text(heavy_derivation(), "heavy.toml"));
  kernel::CheckOptions options;
  options.total_work_units = 1;
  const kernel::CheckedDerivation checked = kernel::check(model, options);
  EXPECT_LE(checked.work_spent(), 1U);
  EXPECT_NE(checked.verdict(), kernel::Verdict::proved);
  // The construction is the first proof work: it stops there, and no step
  // is PROVED on top of it.
  ASSERT_FALSE(checked.setup().empty());
  EXPECT_EQ(checked.setup().front().verdict(), kernel::Verdict::unproved);
  EXPECT_THAT(dc::report::claim_message(checked.setup().front()),
              HasSubstr("total work budget of 1 units for this derivation file exceeded"));
  for (const auto& step : checked.steps()) EXPECT_NE(step.verdict(), kernel::Verdict::proved);
}

// The comparison of the methods across files has its own total, named so.
TEST(HardeningLimits, TotalWorkOfTheComparisonIsNamedAsSuch) {
  std::vector<kernel::CheckedDerivation> checked;
  for (const char* file : {"derivations/harris-1962-matrix-product.toml",
                           "derivations/harris-1962-substitution.toml"}) {
    checked.push_back(kernel::check(
        std::make_shared<derivation::Derivation>(derivation::load_file(source_path(file)))));
  }
  kernel::CheckOptions options;
  options.total_work_units = 1;
  const auto comparisons = kernel::compare_methods({&checked[0], &checked[1]}, options);
  ASSERT_FALSE(comparisons.empty());
  for (const auto& c : comparisons) {
    EXPECT_EQ(c.claim().verdict(), kernel::Verdict::unproved) << c.entry();
    EXPECT_THAT(dc::report::claim_message(c.claim()),
                HasSubstr("total work budget of 1 units for the comparison of the methods"));
  }
}

// --time-limit: a wall-clock backstop, off by default. Far under what the
// heavy step takes, it is UNPROVED saying so; 0 is no limit.
TEST(HardeningLimits, TimeLimitPerFileIsUnprovedWithTheReason) {
  const TempDir dir;
  const std::string heavy = dir.file("heavy.toml", heavy_derivation());
  const RunResult r = run_derivcheck({"verify", "--time-limit", "0.000001", heavy});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_THAT(r.out, HasSubstr("UNPROVED"));
  EXPECT_THAT(r.out, HasSubstr("time limit of 0.001 s for this derivation file reached"));
  EXPECT_THAT(r.out, HasSubstr("(raise it with --time-limit"));
  EXPECT_EQ(run_derivcheck({"verify", "--time-limit", "0", heavy}).exit_code, 0);
  const RunResult negative = run_derivcheck({"verify", "--time-limit", "-1", heavy});
  EXPECT_EQ(negative.exit_code, 2);
  EXPECT_THAT(negative.err, HasSubstr("--time-limit"));
}

TEST(HardeningLimits, PerFileLimitsAreOfferedWhereFilesAreChecked) {
  for (const char* command : {"verify", "report", "explain"}) {
    const RunResult help = run_derivcheck({command, "--help"});
    EXPECT_THAT(help.out, HasSubstr("--max-total-work")) << command;
    EXPECT_THAT(help.out, HasSubstr("--time-limit")) << command;
  }
  const RunResult prove = run_derivcheck({"prove", "--max-total-work", "5", "x", "x"});
  EXPECT_EQ(prove.exit_code, 2);
}

// ------------------------------------------------------------------ expansion

// A power of a sum where the kernel, its suggestions, its messages or the
// report would call GiNaC's expand(): (5 terms)^3000 has about 3.4 * 10^12
// terms, on which GiNaC throws std::bad_alloc (exit 70 before) or runs for
// hours. Each file must get its verdict, exit 1, quickly.
const std::string huge_power = "(sin(phi) + cos(phi) + sin(omega) + cos(omega) + sin(kappa))^3000";

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

TEST(HardeningLimits, ExpansionOfAPowerOfASumIsBoundedEverywhere) {
  const TempDir dir;
  const std::string spherical_result = dir.file("result.toml", with_first_result(huge_power));
  const std::string spherical_side = dir.file(
      "side.toml",
      replaced(small_derivation(), "value = '90deg - phi'", "value = '" + huge_power + "'"));
  const std::string substitution = dir.file(
      "substitution.toml",
      replaced(read_text(source_path("derivations/harris-1962-substitution.toml")),
               "expanded = 'sin(phi)*xs + (-cos(phi)*sin(omega))*ys + cos(phi)*cos(omega)*zs'",
               "expanded = '" + huge_power + "'"));
  const std::string products = dir.file(
      "products.toml",
      replaced(read_text(source_path("derivations/harris-1962-matrix-product.toml")),
               "instance = 'cos(phi)*1 + 0*0 + (-sin(phi))*0'", "instance = '" + huge_power + "'"));
  for (const std::string& file : {spherical_result, spherical_side, substitution, products}) {
    const RunResult r = run_derivcheck({"verify", file});
    EXPECT_EQ(r.exit_code, 1) << file << "\n" << r.out << r.err;
    EXPECT_THAT(r.out, ::testing::AnyOf(HasSubstr("REFUTED"), HasSubstr("UNPROVED"))) << file;
    EXPECT_EQ(r.err, "") << file;
  }
  const RunResult sub = run_derivcheck({"verify", substitution});
  EXPECT_THAT(sub.out, HasSubstr("too large to expand (over 20000 terms)"));
  const RunResult report =
      run_derivcheck({"report", "--no-pdf", "--out", dir.path() + "/report", spherical_result});
  EXPECT_EQ(report.exit_code, 1) << report.out << report.err;
  EXPECT_TRUE(std::filesystem::exists(dir.path() + "/report/README.md"));
}

}  // namespace
}  // namespace dc::test
