#include "cli/derivation_skeleton.hpp"

#include <array>
#include <cstddef>
#include <sstream>
#include <stdexcept>

#include "expr/printer.hpp"
#include "expr/symbol_table.hpp"

namespace dc::cli {
namespace {

using methods::Axis;
using methods::Matrix3;

std::size_t index_of(Axis axis) { return static_cast<std::size_t>(axis); }
std::string letter(std::size_t index) { return std::string(1, static_cast<char>('x' + index)); }

// TeX for an angle: the Greek letter its name spells, else the name upright.
std::string tex_of(const std::string& name) {
  static const std::array<const char*, 23> greek{
      "alpha", "beta",    "gamma",  "delta", "epsilon", "zeta",  "eta",   "theta",
      "iota",  "kappa",   "lambda", "mu",    "nu",      "xi",    "rho",   "sigma",
      "tau",   "upsilon", "phi",    "chi",   "psi",     "omega", "varphi"};
  for (const char* g : greek) {
    if (name == g) return "\\" + name;
  }
  return "\\mathrm{" + name + "}";
}

// Whether the letter `t`, moved by rotation k, is still moved by a later one
// (then its image gets a primed or numbered name, else its final name).
bool moved_later(const std::vector<Axis>& axes, std::size_t k, std::size_t t) {
  for (std::size_t later = k + 1; later < axes.size(); ++later) {
    if (index_of(axes[later]) != t) return true;
  }
  return false;
}

// Whether x, y, z in the order s1, s2, s3 is a cyclic (right-handed) order.
bool cyclic(const std::vector<Axis>& axes) {
  return (index_of(axes[1]) + 3 - index_of(axes[0])) % 3 == 1;
}

class Writer {
 public:
  explicit Writer(const SkeletonRequest& request) : r_(request) {
    if (r_.axes.size() != 3 || r_.angles.size() != 3) {
      throw std::invalid_argument("a skeleton needs three rotations and three angles");
    }
    for (const auto& name : r_.angles) angle_values_.emplace_back(symbols_.declare(name));
    for (std::size_t k = 0; k < 3; ++k) {
      elementary_[k] = methods::elementary_passive(r_.axes[k], angle_values_[k]);
    }
    target_row_ = index_of(r_.axes[2]);
    target_column_ = index_of(r_.axes[0]);
  }

  std::string write() {
    header();
    switch (r_.method) {
      case SkeletonMethod::spherical:
        spherical();
        break;
      case SkeletonMethod::matrix_product:
        matrix_product();
        break;
      case SkeletonMethod::substitution:
        substitution();
        break;
    }
    return out_.str();
  }

 private:
  std::string show(const GiNaC::ex& e) { return expr::print(e.expand(), symbols_); }
  std::string target() const {
    return "a" + std::to_string(target_row_ + 1) + std::to_string(target_column_ + 1);
  }
  std::string sequence() const { return methods::sequence_string(r_.axes); }
  std::string angle_list() const {
    return "[\"" + r_.angles[0] + "\", \"" + r_.angles[1] + "\", \"" + r_.angles[2] + "\"]";
  }

  void header() {
    const char* method = r_.method == SkeletonMethod::spherical        ? "spherical"
                         : r_.method == SkeletonMethod::matrix_product ? "matrix-product"
                                                                       : "substitution";
    out_ << "# A starting derivation written by `derivcheck new " << method << " --sequence "
         << sequence() << " --angles " << r_.angles[0] << ',' << r_.angles[1] << ',' << r_.angles[2]
         << "`.\n"
         << "# `derivcheck verify` proves it as it stands. Add a step for each entry,\n"
         << "# then drop `derives` (docs/derivation-format.md).\n\n"
         << "format = 1\n"
         << "title = \"The rotation matrix of the intrinsic sequence " << sequence() << "\"\n"
         << "source = \"the publication this derivation follows\"\n"
         << "method = \"" << method << "\"\n"
         << "# The convention whose passive matrix (`derivcheck matrix " << sequence()
         << "`) every entry is checked against.\n"
         << "reference = { sequence = \"" << sequence()
         << "\", convention = \"intrinsic\", angles = " << angle_list() << " }\n";
    if (r_.method != SkeletonMethod::substitution) {
      out_ << "# The entries this file derives; without the key, all nine.\n"
           << "derives = [\"" << target() << "\"]\n";
    }
    if (r_.method == SkeletonMethod::matrix_product) {
      out_ << "rotation-matrix = \"R\"          # the product whose entries are the a_ij\n";
    }
    if (r_.method == SkeletonMethod::substitution) {
      out_ << "coordinates = [\"xs\", \"ys\", \"zs\"]   # the original coordinates x*, y*, z*\n";
    }
    out_ << '\n';
    for (const auto& name : r_.angles) {
      out_ << "[angles." << name << "]\ntex = '" << tex_of(name) << "'\n"
           << "domain = ['0deg', '90deg']     # the open interval the angle lies in\n\n";
    }
  }

  void spherical() {
    out_ << "[axes]\nnew = [\"x\", \"y\", \"z\"]           # rows: the rotated axes\n"
         << "old = [\"x*\", \"y*\", \"z*\"]        # columns: a_ij is the cosine of arc "
            "(new_i, old_j)\n\n"
         << "# Each rotation turns the points of the frame counter-clockwise about its axis.\n"
         << "[points]\n";
    std::array<std::string, 3> current{"x*", "y*", "z*"};
    for (std::size_t t = 0; t < 3; ++t) {
      out_ << '"' << current[t] << "\" = { axis = \"" << letter(t) << "\" }\n";
    }
    std::string pole;  // the second rotation's axis
    for (std::size_t k = 0; k < 3; ++k) {
      const std::size_t s = index_of(r_.axes[k]);
      if (k == 1) pole = current[s];
      for (std::size_t t = 0; t < 3; ++t) {
        if (t == s) continue;
        const std::string image = moved_later(r_.axes, k, t) ? current[t] + "'" : letter(t);
        out_ << '"' << image << "\" = { rotate = \"" << current[t] << "\", about = \"" << current[s]
             << "\", angle = '" << r_.angles[k] << "' }\n";
        current[t] = image;
      }
    }
    // The new axis s3 and the old axis s1 both lie on the equator of the
    // second rotation's axis, so the angle there is the arc between them.
    const std::string a = letter(target_row_);
    const std::string b = letter(target_column_) + "*";
    const std::string& middle = r_.angles[1];
    const bool proper = target_row_ == target_column_;
    const std::string angle = proper            ? middle
                              : cyclic(r_.axes) ? "90deg - " + middle
                                                : "90deg + " + middle;
    const std::string result = proper            ? "cos(" + middle + ")"
                               : cyclic(r_.axes) ? "sin(" + middle + ")"
                                                 : "-sin(" + middle + ")";
    out_ << "\n# One step: the law of cosines in the triangle of the new axis " << a
         << ", the old axis " << b << "\n# and the second rotation's axis " << pole
         << ", which is 90 degrees from both.\n"
         << "[[steps]]\nid = \"" << target() << "\"\nequation = \"(1)\"\ntarget = \"" << target()
         << "\"\narc = [\"" << a << "\", \"" << b << "\"]\ntriangle = [\"" << a << "\", \"" << b
         << "\", \"" << pole << "\"]\nrule = \"law-of-cosines\"\n"
         << "instance = 'cos(90deg)*cos(90deg) + sin(90deg)*sin(90deg)*cos(" << angle << ")'\n"
         << "result = '" << result << "'\n\n"
         << "[[steps.claims]]\npole = \"" << pole << "\"\nequator = [\"" << a << "\", \"" << b
         << "\"]\nwhy = \"" << pole << " is the axis of the second rotation, 90 degrees from " << b
         << " and from " << a << "\"\n\n"
         << "[[steps.claims]]\narc = [\"" << pole << "\", \"" << a << "\"]\nvalue = '90deg'\n"
         << "why = \"" << a << " lies on the equator of " << pole << "\"\n\n"
         << "[[steps.claims]]\narc = [\"" << pole << "\", \"" << b << "\"]\nvalue = '90deg'\n"
         << "why = \"" << b << " lies on the equator of " << pole << "\"\n\n"
         << "[[steps.claims]]\nangle = [\"" << a << "\", \"" << pole << "\", \"" << b
         << "\"]\nvalue = '" << angle << "'\n"
         << "why = \"the angle at the pole " << pole
         << " is the arc between the two points on its equator\"\n";
  }

  void write_matrix(const Matrix3& m) {
    out_ << "entries = [";
    for (std::size_t i = 0; i < 3; ++i) {
      out_ << (i == 0 ? "[" : ", [");
      for (std::size_t j = 0; j < 3; ++j) out_ << (j == 0 ? "'" : ", '") << show(m[i][j]) << "'";
      out_ << "]";
    }
    out_ << "]\n\n";
  }

  // Row `row` of `left` times column `column` of `right`, as written by hand.
  std::string row_times_column(const Matrix3& left, const Matrix3& right, std::size_t row,
                               std::size_t column) {
    std::string text;
    for (std::size_t k = 0; k < 3; ++k) {
      text += (k == 0 ? "(" : " + (") + show(left[row][k]) + ")*(" + show(right[k][column]) + ")";
    }
    return text;
  }

  void matrix_product() {
    out_ << "# The passive plane rotations, as in `derivcheck matrix`.\n";
    for (std::size_t k = 0; k < 3; ++k) {
      out_ << "[matrices." << r_.angles[k] << "]\naxis = \"" << letter(index_of(r_.axes[k]))
           << "\"\nangle = '" << r_.angles[k] << "'\n";
      write_matrix(elementary_[k]);
    }
    out_ << "# Intrinsic: the later rotation multiplies from the left.\n"
         << "[[products]]\nname = \"P\"\nfactors = [\"" << r_.angles[1] << "\", \"" << r_.angles[0]
         << "\"]\n\n[[products]]\nname = \"R\"\nfactors = [\"" << r_.angles[2] << "\", \"P\"]\n\n";
    const Matrix3 p = methods::multiply(elementary_[1], elementary_[0]);
    out_ << "# The column of P that the entry of R needs, then the entry.\n";
    for (std::size_t row = 0; row < 3; ++row) {
      const std::string id = "p" + std::to_string(row + 1) + std::to_string(target_column_ + 1);
      out_ << "[[steps]]\nid = \"" << id << "\"\nequation = \"P[" << row + 1 << ','
           << target_column_ + 1 << "]\"\nproduct = \"P\"\ntarget = \"" << id << "\"\ninstance = '"
           << row_times_column(elementary_[1], elementary_[0], row, target_column_)
           << "'\nresult = '" << show(p[row][target_column_]) << "'\n\n";
    }
    const Matrix3 rotation = methods::multiply(elementary_[2], p);
    out_ << "[[steps]]\nid = \"" << target() << "\"\nequation = \"R[" << target_row_ + 1 << ','
         << target_column_ + 1 << "]\"\nproduct = \"R\"\ntarget = \"" << target()
         << "\"\ninstance = '" << row_times_column(elementary_[2], p, target_row_, target_column_)
         << "'\nresult = '" << show(rotation[target_row_][target_column_]) << "'\n";
  }

  void substitution() {
    std::array<std::string, 3> current{"xs", "ys", "zs"};
    std::array<GiNaC::ex, 3> coordinate;
    for (std::size_t t = 0; t < 3; ++t) coordinate[t] = symbols_.declare(current[t]);
    for (std::size_t k = 0; k < 3; ++k) {
      const std::size_t s = index_of(r_.axes[k]);
      std::array<std::string, 3> next = current;
      for (std::size_t t = 0; t < 3; ++t) {
        if (t != s)
          next[t] = moved_later(r_.axes, k, t) ? letter(t) + std::to_string(k + 1) : letter(t);
      }
      out_ << "[[rotations]]\nid = \"" << r_.angles[k] << "\"\naxis = \"" << letter(s)
           << "\"\nangle = '" << r_.angles[k] << "'\nfrom = [\"" << current[0] << "\", \""
           << current[1] << "\", \"" << current[2] << "\"]\nto = [\"" << next[0] << "\", \""
           << next[1] << "\", \"" << next[2] << "\"]\n";
      std::array<GiNaC::ex, 3> moved = coordinate;
      for (std::size_t t = 0; t < 3; ++t) {
        if (t == s) continue;
        GiNaC::ex value = 0;
        for (std::size_t j = 0; j < 3; ++j) value += elementary_[k][t][j] * coordinate[j];
        const GiNaC::symbol symbol = symbols_.declare(next[t]);
        out_ << "equations." << next[t] << " = '" << show(value) << "'\n";
        moved[t] = symbol;
      }
      out_ << '\n';
      coordinate = moved;
      current = next;
    }
    const Matrix3 rotation =
        methods::multiply(elementary_[2], methods::multiply(elementary_[1], elementary_[0]));
    out_ << "# Each final coordinate in the original ones: its coefficients are a row of R.\n";
    const std::array<const char*, 3> originals{"xs", "ys", "zs"};
    for (std::size_t i = 0; i < 3; ++i) {
      std::string expanded;
      for (std::size_t j = 0; j < 3; ++j) {
        expanded += (j == 0 ? "(" : " + (") + show(rotation[i][j]) + ")*" + originals[j];
      }
      out_ << "[[steps]]\nid = \"" << letter(i) << "\"\nequation = \"" << letter(i) << " = a"
           << i + 1 << "1 x* + a" << i + 1 << "2 y* + a" << i + 1 << "3 z*\"\ndefines = \""
           << letter(i) << "\"\nexpanded = '" << expanded << "'\n"
           << (i < 2 ? "\n" : "");
    }
  }

  const SkeletonRequest& r_;
  expr::SymbolTable symbols_;
  std::vector<GiNaC::ex> angle_values_;
  std::array<Matrix3, 3> elementary_;
  std::size_t target_row_ = 0;
  std::size_t target_column_ = 0;
  std::ostringstream out_;
};

}  // namespace

std::vector<std::string> substitution_coordinate_names(const std::vector<Axis>& axes) {
  std::vector<std::string> names{"xs", "ys", "zs", "x", "y", "z"};
  for (std::size_t k = 0; k < axes.size(); ++k) {
    for (std::size_t t = 0; t < 3; ++t) names.push_back(letter(t) + std::to_string(k + 1));
  }
  return names;
}

std::string derivation_skeleton(const SkeletonRequest& request) { return Writer(request).write(); }

}  // namespace dc::cli
