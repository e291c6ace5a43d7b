// The baseline of the chain benchmark: the trig normal form of docs/architecture.md, "The kernel's
// mathematics" done with GiNaC's own operations, as one would write it without derivcheck's kernel.
// For an expression in sin and cos of plain symbols: expand, substitute s_k = sin(t_k), c_k =
// cos(t_k), and take the remainder by s_k^2 + c_k^2 - 1 in s_k for each angle (the relations are a
// Groebner basis, so the result is unique and an identity holds iff it is 0).
//
// `naive-normal-form N [--det]` builds the intrinsic chain of N rotations
// about the axes x, y, z, x, ... (the same chain as `derivcheck matrix
// xyzx...`), reducing each entry after every rotation as derivcheck does,
// then decides the nine entries of R*R^T = I, and with --det also
// det(R) = 1 (derivcheck's --prove orthogonal decides both; the benchmark's
// baseline is R*R^T = I alone). Exit 0 when all hold.

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

#include <ginac/ginac.h>

namespace {

using GiNaC::ex;
using Matrix3 = std::array<std::array<ex, 3>, 3>;

struct Angle {
  GiNaC::symbol t, s, c;  // the angle, and the stand-ins for its sin and cos
};

class NaiveNormalForm {
 public:
  explicit NaiveNormalForm(const std::vector<Angle>& angles) : angles_(angles) {
    for (const Angle& a : angles_) {
      to_polynomial_[GiNaC::sin(a.t)] = a.s;
      to_polynomial_[GiNaC::cos(a.t)] = a.c;
    }
  }

  [[nodiscard]] ex reduce(const ex& e) const {
    ex p = e.expand().subs(to_polynomial_).expand();
    for (const Angle& a : angles_) {
      p = GiNaC::rem(p, GiNaC::pow(a.s, 2) + GiNaC::pow(a.c, 2) - 1, a.s).expand();
    }
    return p;
  }

 private:
  const std::vector<Angle>& angles_;
  GiNaC::exmap to_polynomial_;
};

// The passive rotation about axis 0, 1, 2 (x, y, z) in the polynomial
// stand-ins: rows p and q of the turned plane mix as derivcheck's do.
Matrix3 elementary(std::size_t axis, const Angle& a) {
  const ex c = a.c, s = a.s, one = 1, zero = 0;
  switch (axis) {
    case 0:
      return {{{one, zero, zero}, {zero, c, s}, {zero, -s, c}}};
    case 1:
      return {{{c, zero, -s}, {zero, one, zero}, {s, zero, c}}};
    default:
      return {{{c, s, zero}, {-s, c, zero}, {zero, zero, one}}};
  }
}

Matrix3 multiply(const Matrix3& a, const Matrix3& b) {
  Matrix3 m;
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = 0; j < 3; ++j)
      m[i][j] = a[i][0] * b[0][j] + a[i][1] * b[1][j] + a[i][2] * b[2][j];
  return m;
}

}  // namespace

int main(int argc, char** argv) {
  const bool with_det = argc == 3 && std::string(argv[2]) == "--det";
  if ((argc != 2 && !with_det) || std::atoi(argv[1]) < 1) {
    std::cerr << "usage: naive-normal-form N [--det]   (N >= 1 rotations about x, y, z, x, ...)\n";
    return 2;
  }
  const auto n = static_cast<std::size_t>(std::atoi(argv[1]));
  std::vector<Angle> angles;
  for (std::size_t k = 1; k <= n; ++k) {
    const std::string name = std::to_string(k);
    angles.push_back(
        {GiNaC::symbol("t" + name), GiNaC::symbol("s" + name), GiNaC::symbol("c" + name)});
  }
  const NaiveNormalForm normal_form(angles);

  // Intrinsic: R <- M_k R, each entry reduced after every rotation. The
  // stand-ins are already polynomial, so reduce only expands and divides.
  Matrix3 r = elementary(0, angles[0]);
  for (std::size_t k = 1; k < n; ++k) {
    const Matrix3 product = multiply(elementary(k % 3, angles[k]), r);
    for (std::size_t i = 0; i < 3; ++i)
      for (std::size_t j = 0; j < 3; ++j) r[i][j] = normal_form.reduce(product[i][j]);
  }

  bool all_hold = true;
  std::size_t largest_entry = 0;
  for (const auto& row : r)
    for (const ex& e : row)
      largest_entry =
          std::max<std::size_t>(largest_entry, GiNaC::is_a<GiNaC::add>(e) ? e.nops() : 1);
  for (std::size_t i = 0; i < 3; ++i) {
    for (std::size_t j = 0; j < 3; ++j) {
      const ex entry = r[i][0] * r[j][0] + r[i][1] * r[j][1] + r[i][2] * r[j][2];
      const bool holds = normal_form.reduce(entry - (i == j ? 1 : 0)).is_zero();
      std::cout << "(R*R^T)_" << i + 1 << j + 1 << " = " << (i == j ? 1 : 0) << ": "
                << (holds ? "holds" : "FAILS") << '\n';
      all_hold = all_hold && holds;
    }
  }
  if (with_det) {
    const ex det = r[0][0] * (r[1][1] * r[2][2] - r[1][2] * r[2][1]) -
                   r[0][1] * (r[1][0] * r[2][2] - r[1][2] * r[2][0]) +
                   r[0][2] * (r[1][0] * r[2][1] - r[1][1] * r[2][0]);
    const bool det_holds = normal_form.reduce(det - 1).is_zero();
    std::cout << "det(R) = 1: " << (det_holds ? "holds" : "FAILS") << '\n';
    all_hold = all_hold && det_holds;
  }
  std::cout << "largest entry of R: " << largest_entry << " terms\n";
  return all_hold ? 0 : 1;
}
