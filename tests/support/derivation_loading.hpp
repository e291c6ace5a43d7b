#pragma once
// What the derivation loader's tests share: a minimal file of each method,
// edits of them, and the error lines load_text and load_file give.

#include <fstream>
#include <string>
#include <string_view>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "derivation/loader.hpp"

namespace dc::derivation::loader_test {

inline constexpr std::string_view spherical_file = R"toml(format = 1
title = "Minimal spherical"
source = "Test source"
method = "spherical"
note = "a note"

[angles.phi]
tex = '\varphi'
domain = ['0deg', '90deg']

[axes]
new = ["x", "y", "z"]
old = ["x*", "y*", "z*"]

[points]
"x*" = { axis = "x" }
"y*" = { axis = "y" }
"z*" = { axis = "z" }
"x" = { rotate = "x*", about = "z*", angle = 'phi' }
"y" = { rotate = "y*", about = "z*", angle = 'phi', note = "turned" }
"z" = { axis = "z" }

[[steps]]
id = "a12"
equation = "(3)"
figure = 3
target = "a12"
arc = ["x", "y*"]
triangle = ["x", "y*", "x*"]
transcribed = "xy*x*"
rule = "arc-difference"
instance = 'cos(90deg - phi)'
result = 'sin(phi)'
text = "words"

[[steps.claims]]
arc = ["x*", "y*"]
value = '90deg'
why = "axes are orthogonal"

[[steps.claims]]
right-angle = ["x", "x*", "y*"]
why = "a right angle"

[[steps.claims]]
pole = "z*"
equator = ["x*", "y*", "x"]
why = "a pole"

[[steps.claims]]
angle = ["x", "z*", "x*"]
value = 'phi'
why = "the rotation"
)toml";

inline constexpr std::string_view matrix_product_file = R"toml(format = 1
title = "Minimal matrix product"
source = "Test source"
method = "matrix-product"
rotation-matrix = "R"

[angles.omega]
tex = '\omega'
domain = ['-90deg', '90deg']

[angles.phi]
tex = '\varphi'
domain = ['0', '1']

[matrices.omega]
axis = "x"
angle = 'omega'
entries = [['1', '0', '0'], ['0', 'cos(omega)', 'sin(omega)'], ['0', '-sin(omega)', 'cos(omega)']]

[matrices.phi]
axis = "y"
angle = 'phi'
entries = [['cos(phi)', '0', '-sin(phi)'], ['0', '1', '0'], ['sin(phi)', '0', 'cos(phi)']]

[[products]]
name = "P"
factors = ["phi", "omega"]

[[products]]
name = "R"
factors = ["P", "omega"]

[[steps]]
id = "p11"
equation = "(12)"
product = "P"
target = "p11"
instance = 'cos(phi)*1 + 0*0 + (-sin(phi))*0'
result = 'cos(phi)'
)toml";

inline constexpr std::string_view substitution_file = R"toml(format = 1
title = "Minimal substitution"
source = "Test source"
method = "substitution"
coordinates = ["xs", "ys", "zs"]

[angles.omega]
tex = '\omega'
domain = ['0deg', '90deg']

[angles.phi]
tex = '\varphi'
domain = ['0deg', '90deg']

[[rotations]]
id = "omega"
axis = "x"
angle = 'omega'
from = ["xs", "ys", "zs"]
to = ["xs", "y1", "z1"]
equations.z1 = '-ys*sin(omega) + zs*cos(omega)'
equations.y1 = 'ys*cos(omega) + zs*sin(omega)'
text = "first"

[[rotations]]
id = "phi"
axis = "y"
angle = 'phi'
from = ["xs", "y1", "z1"]
to = ["x", "y1", "z"]
equations = { x = 'xs*cos(phi) - z1*sin(phi)', z = 'xs*sin(phi) + z1*cos(phi)' }

[[steps]]
id = "x"
equation = "(20)"
defines = "x"
expanded = 'cos(phi)*xs - sin(phi)*(-ys*sin(omega) + zs*cos(omega))'
text = "words"
)toml";

// `text` with the first `from` replaced by `to` (which must be there).
inline std::string replaced(std::string_view text, std::string_view from, std::string_view to) {
  std::string result(text);
  const auto at = result.find(from);
  EXPECT_NE(at, std::string::npos) << "no '" << from << "' in the test file";
  if (at != std::string::npos) result.replace(at, from.size(), to);
  return result;
}

// "LINE:COL" of the first `marker` in `text` (+ `offset` code points),
// columns in code points.
inline std::string at(std::string_view text, std::string_view marker, std::size_t offset = 0) {
  const auto byte = text.find(marker);
  EXPECT_NE(byte, std::string::npos) << "no '" << marker << "' in the test file";
  std::size_t line = 1;
  std::size_t column = 1;
  for (std::size_t i = 0; i < byte; ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else if ((static_cast<unsigned char>(text[i]) & 0xC0u) != 0x80u) {
      ++column;
    }
  }
  return std::to_string(line) + ":" + std::to_string(column + offset);
}

inline std::vector<std::string> errors_of(std::string_view text, const LoadLimits& limits = {}) {
  try {
    (void)load_text(text, "t.toml", limits);
  } catch (const LoadError& error) {
    return error.lines();
  }
  return {};
}

// The one error line of `text`.
inline std::string error_of(std::string_view text) {
  const auto lines = errors_of(text);
  EXPECT_EQ(lines.size(), 1u) << ::testing::PrintToString(lines);
  return lines.empty() ? "(no error)" : lines.front();
}

inline std::vector<std::string> file_errors_of(const std::string& path,
                                               const LoadLimits& limits = {}) {
  try {
    (void)load_file(path, limits);
  } catch (const LoadError& error) {
    return error.lines();
  }
  return {};
}

inline void write_file(const std::string& path, std::string_view content) {
  std::ofstream(path, std::ios::binary) << content;
}

inline std::string err(std::string_view position, std::string_view message) {
  return "t.toml:" + std::string(position) + ": error: " + std::string(message);
}

inline SourcePosition position(std::size_t line, std::size_t column) { return {line, column}; }

}  // namespace dc::derivation::loader_test
