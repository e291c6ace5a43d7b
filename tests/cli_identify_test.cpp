// Tests of `derivcheck identify`, run as a process: the output of `derivcheck
// matrix --format json` is a valid input; the paper's matrix, its transpose
// and z-x-z are named with the exact list of conventions; a non-rotation is
// refused with the entries that disagree; bad JSON and bad entries are exit
// 65 with file:line:col.

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/test_support.hpp"

namespace dc::cli {
namespace {

using dc::test::run_derivcheck;
using testing::HasSubstr;
using Json = nlohmann::ordered_json;

class IdentifyCommand : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = dc::test::make_temp_dir(); }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  std::string write(const std::string& name, const std::string& content) {
    const std::string path = (dir_ / name).string();
    std::ofstream(path, std::ios::binary) << content;
    return path;
  }
  // The JSON `derivcheck matrix ARGS --format json` prints, saved as a file.
  std::string matrix_file(const std::string& name, std::vector<std::string> args) {
    args.insert(args.begin(), "matrix");
    args.insert(args.end(), {"--format", "json"});
    const auto r = run_derivcheck(args);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return write(name, r.out);
  }

  std::filesystem::path dir_;
};

// "xyz intrinsic passive omega,phi,kappa" for each match, and checks the keys.
std::vector<std::string> matches(const std::string& out) {
  const Json j = Json::parse(out);
  std::vector<std::string> lines;
  for (const auto& m : j["matches"]) {
    std::vector<std::string> keys;
    for (const auto& item : m.items()) keys.push_back(item.key());
    EXPECT_EQ(keys, (std::vector<std::string>{"sequence", "convention", "transposed", "angle_order",
                                              "negated", "verdict"}));
    EXPECT_EQ(m["verdict"], "PROVED");
    std::string line = m["sequence"].get<std::string>() + " " + m["convention"].get<std::string>() +
                       (m["transposed"].get<bool>() ? " transposed " : " passive ");
    for (std::size_t k = 0; k < 3; ++k) {
      const std::string name = m["angle_order"][k].get<std::string>();
      bool negated = false;
      for (const auto& n : m["negated"]) negated = negated || n == name;
      line += (k == 0 ? "" : ",") + std::string(negated ? "-" : "") + name;
    }
    lines.push_back(line);
  }
  return lines;
}

TEST_F(IdentifyCommand, NamesThePapersMatrixFromMatrixJson) {
  const std::string file = matrix_file("paper.json", {"xyz"});
  const auto r = run_derivcheck({"identify", "--matrix-json", file, "--format", "json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  EXPECT_EQ(matches(r.out), (std::vector<std::string>{
                                "xyz intrinsic passive omega,phi,kappa",
                                "zyx extrinsic passive kappa,phi,omega",
                                "xyz extrinsic transposed -omega,-phi,-kappa",
                                "zyx intrinsic transposed -kappa,-phi,-omega",
                            }));
  EXPECT_FALSE(Json::parse(r.out).contains("nearest"));
}

TEST_F(IdentifyCommand, TextNamesEachMatchWithTheCommandThatPrintsIt) {
  const std::string file = matrix_file("paper.json", {"xyz"});
  const auto r = run_derivcheck({"identify", "--matrix-json", file});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr(file + ": 4 conventions give this table, each proved entry by "
                                      "entry (9 of 9 PROVED; 2304 candidates"));
  EXPECT_THAT(r.out, HasSubstr("\n  xyz intrinsic, passive, angles omega, phi, kappa  (derivcheck "
                               "matrix xyz --intrinsic --angles omega,phi,kappa)\n"));
  EXPECT_THAT(r.out, HasSubstr("\n  zyx intrinsic, transposed, angles -kappa, -phi, -omega\n"));
}

TEST_F(IdentifyCommand, NamesTheTransposeAndZxz) {
  const auto active =
      run_derivcheck({"identify", "--matrix-json", matrix_file("active.json", {"xyz", "--active"}),
                      "--format", "json"});
  ASSERT_EQ(active.exit_code, 0) << active.err;
  EXPECT_EQ(matches(active.out), (std::vector<std::string>{
                                     "xyz intrinsic transposed omega,phi,kappa",
                                     "zyx extrinsic transposed kappa,phi,omega",
                                     "xyz extrinsic passive -omega,-phi,-kappa",
                                     "zyx intrinsic passive -kappa,-phi,-omega",
                                 }));
  const auto zxz = run_derivcheck({"identify", "--matrix-json",
                                   matrix_file("zxz.json", {"zxz", "--angles", "phi,theta,psi"}),
                                   "--format", "json", "--no-negated"});
  ASSERT_EQ(zxz.exit_code, 0) << zxz.err;
  EXPECT_EQ(matches(zxz.out), (std::vector<std::string>{"zxz intrinsic passive phi,theta,psi",
                                                        "zxz extrinsic passive psi,theta,phi"}));
}

TEST_F(IdentifyCommand, AHandWrittenTableInAnyAngleOrder) {
  const std::string file = write("table.json", R"json({
  "angles": ["kappa", "ω", "phi"],
  "matrix": [
    ["cos(φ)*cos(κ)", "cos(ω)*sin(κ) + sin(ω)*sin(φ)*cos(κ)", "sin(ω)*sin(κ) - cos(ω)*sin(φ)*cos(κ)"],
    ["-cos(φ)*sin(κ)", "cos(ω)*cos(κ) - sin(ω)*sin(φ)*sin(κ)", "sin(ω)*cos(κ) + cos(ω)*sin(φ)*sin(κ)"],
    ["sin(φ)", "-sin(ω)*cos(φ)", "cos(ω)*cos(φ)"]
  ]
})json");
  const auto r = run_derivcheck({"identify", "--matrix-json", file, "--format", "json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  ASSERT_FALSE(matches(r.out).empty());
  EXPECT_EQ(matches(r.out).front(), "xyz intrinsic passive omega,phi,kappa");
}

TEST_F(IdentifyCommand, RefusesAWrongSignWithTheDisagreeingEntry) {
  const std::string file =
      write("wrong.json", R"json({"angles": ["omega", "phi", "kappa"], "matrix": [
    ["cos(phi)*cos(kappa)", "cos(omega)*sin(kappa) + sin(omega)*sin(phi)*cos(kappa)", "sin(omega)*sin(kappa) - cos(omega)*sin(phi)*cos(kappa)"],
    ["-cos(phi)*sin(kappa)", "cos(omega)*cos(kappa) - sin(omega)*sin(phi)*sin(kappa)", "sin(omega)*cos(kappa) + cos(omega)*sin(phi)*sin(kappa)"],
    ["sin(phi)", "sin(omega)*cos(phi)", "cos(omega)*cos(phi)"]]})json");
  const auto r = run_derivcheck({"identify", "--matrix-json", file, "--format", "json"});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  const Json j = Json::parse(r.out);
  EXPECT_TRUE(j["matches"].empty());
  const Json& nearest = j["nearest"];
  EXPECT_EQ(nearest["sequence"], "xyz");
  EXPECT_EQ(nearest["convention"], "intrinsic");
  EXPECT_EQ(nearest["transposed"], false);
  EXPECT_EQ(nearest["equal_entries"], 8);
  ASSERT_EQ(nearest["disagreeing"].size(), 1u);
  const Json& entry = nearest["disagreeing"][0];
  EXPECT_EQ(entry["entry"], "a32");
  EXPECT_EQ(entry["table"], "sin(omega)*cos(phi)");
  EXPECT_EQ(entry["expected"], "-sin(omega)*cos(phi)");
  EXPECT_EQ(entry["verdict"], "REFUTED");
  // The one counterexample shape (report/counterexample_json.hpp): left is the table's entry.
  const Json& point = entry["counterexample"];
  EXPECT_EQ(point["degrees"], Json({{"omega", "30"}, {"phi", "45"}}));
  EXPECT_EQ(point["left"].get<std::string>().rfind(
                "0.35355339059327376220042218105242451964241796884", 0),
            0u);
  EXPECT_TRUE(point["right"].is_string());
  EXPECT_EQ(point["exact"], true);
  EXPECT_EQ(point["exact_values"], Json::object());

  const auto text = run_derivcheck({"identify", "--matrix-json", file});
  EXPECT_EQ(text.exit_code, 1);
  EXPECT_THAT(text.out, HasSubstr(": no rotation convention gives this table (2304 candidates"));
  EXPECT_THAT(text.out, HasSubstr("\nnearest: xyz intrinsic, passive, angles omega, phi, kappa  "
                                  "(derivcheck matrix xyz --intrinsic --angles omega,phi,kappa): "
                                  "8 of 9 entries equal\n  a32: REFUTED\n"
                                  "    table:    sin(omega)*cos(phi)\n"
                                  "    expected: -sin(omega)*cos(phi)\n"
                                  "    counterexample: omega = 30deg, phi = 45deg: table "
                                  "0.3535533905932737622004221810524245196424179688442"));
}

TEST_F(IdentifyCommand, RefusesAScaledMatrix) {
  const std::string file = write("scaled.json", R"json({"angles": ["a", "b", "c"], "matrix": [
    ["2*cos(b)*cos(c)", "0", "0"], ["0", "2", "0"], ["0", "0", "2"]]})json");
  const auto r = run_derivcheck({"identify", "--matrix-json", file, "--format", "json"});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_TRUE(Json::parse(r.out)["matches"].empty());
  EXPECT_FALSE(Json::parse(r.out)["nearest"]["disagreeing"].empty());
}

TEST_F(IdentifyCommand, BadJsonIsExit65WithLineAndColumn) {
  const std::string file = write("bad.json",
                                 "{\"angles\": [\"omega\", \"phi\", \"kappa\"],\n"
                                 "  \"matrix\": [[\"1\", \"0\",, \"0\"]]}\n");
  const auto r = run_derivcheck({"identify", "--matrix-json", file});
  EXPECT_EQ(r.exit_code, 65);
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(r.err, file +
                       ":2:24: error: invalid JSON: syntax error while parsing value - "
                       "unexpected ','; expected '[', '{', or a literal\n");
  // Columns count characters: "ω" is one column.
  const std::string greek = write("greek.json", "{\"ω\": x}");
  const auto g = run_derivcheck({"identify", "--matrix-json", greek});
  EXPECT_EQ(g.exit_code, 65);
  EXPECT_THAT(g.err, HasSubstr(greek + ":1:7: error: invalid JSON: "));
  const std::string empty = write("empty.json", "");
  EXPECT_THAT(run_derivcheck({"identify", "--matrix-json", empty}).err,
              HasSubstr(empty + ":1:1: error: invalid JSON: "));
}

TEST_F(IdentifyCommand, BadEntriesAreExit65AtTheirPositionInTheFile) {
  const std::string file = write("entries.json", R"json({"angles": ["omega", "phi", "kappa"],
 "matrix": [["cos(phi)", "x + 1", "0"], ["1", "sin(", "0"], ["0", "0", "1"]]})json");
  const auto r = run_derivcheck({"identify", "--matrix-json", file});
  EXPECT_EQ(r.exit_code, 65);
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(r.err, file + ":2:27: error: a12: unknown symbol 'x' (declared: omega, phi, kappa)\n" +
                       file +
                       ":2:52: error: a22: expected an expression, found the end of the "
                       "expression\n");
}

TEST_F(IdentifyCommand, SchemaErrorsAreExit65) {
  // The error lines without the file name.
  const auto error_of = [&](const std::string& content) {
    const std::string file = write("s.json", content);
    const auto r = run_derivcheck({"identify", "--matrix-json", file});
    EXPECT_EQ(r.exit_code, 65) << content;
    EXPECT_EQ(r.out, "");
    std::string lines = r.err;
    for (std::size_t at; (at = lines.find(file + ":")) != std::string::npos;)
      lines.erase(at, file.size() + 1);
    return lines;
  };
  EXPECT_EQ(error_of("[1, 2]"),
            "1:1: error: expected a JSON object with \"angles\" and \"matrix\"\n");
  EXPECT_EQ(
      error_of(
          R"json({"angles": ["a", "b"], "matrix": [["1","0","0"],["0","1","0"],["0","0","1"]]})json"),
      "1:12: error: \"angles\" must be an array of three angle names, not 2\n");
  EXPECT_EQ(
      error_of(
          R"json({"angles": ["a", "sin", "a"], "matrix": [["1","0","0"],["0","1","0"],["0","0",1]]})json"),
      "1:18: error: 'sin' is reserved in the expression syntax and cannot name an angle\n"
      "1:25: error: angle 'a' is named twice\n"
      "1:70: error: row 3 must be an array of three strings (expressions)\n");
  EXPECT_EQ(
      error_of(R"json({"angles": ["a", "b", "c"], "matrix": [], "matrx": 1})json"),
      "1:39: error: \"matrix\" must be an array of three rows\n"
      "1:43: error: unknown key 'matrx'; identify reads \"angles\" and \"matrix\" (and ignores "
      "the other keys of `derivcheck matrix --format json`)\n");
  EXPECT_EQ(error_of(R"json({"angles": ["a", "b", "c"], "angles": ["a", "b", "c"]})json"),
            "1:1: error: missing key \"matrix\": three rows of three expressions\n"
            "1:29: error: duplicate key 'angles'\n");
}

TEST_F(IdentifyCommand, UnreadableFilesAndUsage) {
  const auto missing = run_derivcheck({"identify", "--matrix-json", (dir_ / "none.json").string()});
  EXPECT_EQ(missing.exit_code, 65);
  EXPECT_THAT(missing.err, HasSubstr("none.json:1:1: error: cannot read the file: "));
  const auto directory = run_derivcheck({"identify", "--matrix-json", dir_.string()});
  EXPECT_EQ(directory.exit_code, 65);
  EXPECT_THAT(directory.err, HasSubstr(":1:1: error: this is a directory, not a JSON file"));
  EXPECT_EQ(run_derivcheck({"identify"}).exit_code, 2);
  EXPECT_EQ(run_derivcheck({"identify", "--matrix-json", "x", "--format", "yaml"}).exit_code, 2);
}

}  // namespace
}  // namespace dc::cli
