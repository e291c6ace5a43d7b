// `derivcheck new`: every skeleton verifies as it stands (PROVED, exit 0),
// for every method and the Tait-Bryan and proper Euler sequences of both
// handednesses, and checks its one entry against the convention's matrix;
// bad sequences and angle names are usage errors with a clear message.

#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "support/test_support.hpp"

namespace dc::test {
namespace {

struct Case {
  std::string method;
  std::string sequence;
};

class NewThenVerify : public ::testing::TestWithParam<Case> {};

TEST_P(NewThenVerify, SkeletonIsProvedAsItStands) {
  const Case& c = GetParam();
  const RunResult made =
      run_derivcheck({"new", c.method, "--sequence", c.sequence, "--angles", "psi,theta,phi"});
  ASSERT_EQ(made.exit_code, 0) << made.err;
  EXPECT_EQ(made.err, "");
  EXPECT_NE(made.out.find("method = \"" + c.method + "\""), std::string::npos) << made.out;
  EXPECT_NE(made.out.find("sequence = \"" + c.sequence + "\""), std::string::npos) << made.out;
  const TempDir dir;
  const std::string file = dir.file("my.toml", made.out);
  const RunResult verified = run_derivcheck({"verify", "--claims", file});
  EXPECT_EQ(verified.exit_code, 0) << made.out << verified.out << verified.err;
  EXPECT_NE(verified.out.find(": PROVED\n"), std::string::npos) << verified.out;
  // The entry is checked against the reference matrix, not only against itself.
  EXPECT_NE(verified.out.find("PROVED: result = a"), std::string::npos) << verified.out;
  EXPECT_EQ(verified.out.find("UNPROVED"), std::string::npos) << verified.out;
}

std::vector<Case> cases() {
  std::vector<Case> all;
  for (const char* method : {"spherical", "matrix-product", "substitution"}) {
    for (const char* sequence : {"xyz", "zyx", "yzx", "xzy", "zxz", "xyx", "yzy", "zyz"}) {
      all.push_back({method, sequence});
    }
  }
  return all;
}

INSTANTIATE_TEST_SUITE_P(EveryMethod, NewThenVerify, ::testing::ValuesIn(cases()),
                         [](const ::testing::TestParamInfo<Case>& param_info) {
                           std::string name =
                               param_info.param.method + "_" + param_info.param.sequence;
                           for (char& ch : name) {
                             if (ch == '-') ch = '_';
                           }
                           return name;
                         });

TEST(New, AWrongSkeletonWouldFail) {
  // The check above is not vacuous: the zyx skeleton with its sign flipped is refuted.
  const RunResult made = run_derivcheck({"new", "spherical", "--sequence", "zyx"});
  ASSERT_EQ(made.exit_code, 0) << made.err;
  std::string text = made.out;
  const std::string result = "result = '-sin(phi)'";
  const auto at = text.find(result);
  ASSERT_NE(at, std::string::npos) << text;
  text.replace(at, result.size(), "result = 'sin(phi)'");
  const TempDir dir;
  const RunResult verified = run_derivcheck({"verify", dir.file("flipped.toml", text)});
  EXPECT_EQ(verified.exit_code, 1) << verified.out;
  EXPECT_NE(verified.out.find("REFUTED"), std::string::npos) << verified.out;
}

TEST(New, DefaultsAreThePapersConvention) {
  const RunResult made = run_derivcheck({"new", "spherical"});
  ASSERT_EQ(made.exit_code, 0) << made.err;
  EXPECT_NE(made.out.find("sequence = \"xyz\""), std::string::npos);
  EXPECT_NE(made.out.find("[angles.omega]"), std::string::npos);
  EXPECT_NE(made.out.find("tex = '\\kappa'"), std::string::npos);
}

struct BadCase {
  std::vector<std::string> args;
  std::string message;
};

TEST(New, BadSequencesAndAnglesAreUsageErrors) {
  const std::vector<BadCase> bad{
      {{"--sequence", "xxz"}, "--sequence 'xxz' turns twice in a row about the same axis"},
      {{"--sequence", "xy"}, "--sequence 'xy' has 2 rotations; a derivation of the rotation"},
      {{"--sequence", "xyzx"}, "--sequence 'xyzx' has 4 rotations"},
      {{"--sequence", "xyw"}, "letter 3 of the rotation sequence is 'w'"},
      {{"--sequence", ""}, "--sequence '':"},
      {{"--angles", "a,b"}, "--angles 'a,b' gives 2 names; give three"},
      {{"--angles", "a,b,c,d"}, "gives 4 names"},
      {{"--angles", "a,,c"}, "--angles: angle 2 is empty"},
      {{"--angles", "a,sin,c"}, "'sin' is reserved"},
      {{"--angles", "a,2b,c"}, "--angles: '2b'"},
      {{"--angles", "a,b,a"}, "'a' is given twice"},
  };
  for (const auto& b : bad) {
    std::vector<std::string> args{"new", "spherical"};
    args.insert(args.end(), b.args.begin(), b.args.end());
    const RunResult r = run_derivcheck(args);
    EXPECT_EQ(r.exit_code, 2) << b.args.back() << ": " << r.err;
    EXPECT_EQ(r.out, "") << b.args.back();
    EXPECT_NE(r.err.find("derivcheck new: error: " + std::string()), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(b.message), std::string::npos) << b.args.back() << ": " << r.err;
  }
  const RunResult unknown = run_derivcheck({"new", "sphere"});
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_NE(unknown.err.find("sphere not in {spherical,matrix-product,substitution}"),
            std::string::npos)
      << unknown.err;
  const RunResult product = run_derivcheck({"new", "matrix-product", "--angles", "P,b,c"});
  EXPECT_EQ(product.exit_code, 2);
  EXPECT_NE(product.err.find("names a product"), std::string::npos) << product.err;
  const RunResult coordinate = run_derivcheck({"new", "substitution", "--angles", "a,x1,c"});
  EXPECT_EQ(coordinate.exit_code, 2);
  EXPECT_NE(coordinate.err.find("names a coordinate"), std::string::npos) << coordinate.err;
}

}  // namespace
}  // namespace dc::test
