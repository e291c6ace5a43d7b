#include "methods/small_angle.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <utility>

#include "expr/printer.hpp"

namespace dc::methods {
namespace {

using GiNaC::ex;

bool is_angle(const ex& e, const std::vector<GiNaC::symbol>& angles) {
  return std::any_of(angles.begin(), angles.end(),
                     [&](const GiNaC::symbol& s) { return e.is_equal(s); });
}

void require_bare_angles(const ex& e, const std::vector<GiNaC::symbol>& angles) {
  const bool sin_or_cos = is_ex_the_function(e, GiNaC::sin) || is_ex_the_function(e, GiNaC::cos);
  if (GiNaC::is_a<GiNaC::function>(e) && !(sin_or_cos && is_angle(e.op(0), angles))) {
    throw std::invalid_argument("first_order: " + expr::describe(e) +
                                " is not the sine or cosine of one angle");
  }
  for (std::size_t i = 0; i < e.nops(); ++i) require_bare_angles(e.op(i), angles);
}

ex at_zero(const ex& e, const std::vector<GiNaC::symbol>& angles) {
  GiNaC::exmap zero;
  for (const auto& a : angles) zero[a] = 0;
  return e.subs(zero);
}

std::string entry_name(std::size_t i, std::size_t j) {
  return std::to_string(i + 1) + std::to_string(j + 1);
}

}  // namespace

Matrix3 first_order(const Matrix3& r, const std::vector<GiNaC::symbol>& angles) {
  // Each angle a becomes eps*a (sin a -> eps*a, cos a -> 1 + O(eps^2)); the
  // first-order matrix is the part of degree <= 1 in eps. GiNaC substitutes
  // inside sin(a) before it matches sin(a) itself, so sin and cos go first,
  // to a stand-in t, then bare angles, then t back to a.
  const GiNaC::symbol eps("eps");
  GiNaC::exmap functions;
  GiNaC::exmap bare;
  GiNaC::exmap back;
  for (const auto& a : angles) {
    const GiNaC::symbol t(a.get_name() + "_small");
    functions[GiNaC::sin(a)] = eps * t;
    functions[GiNaC::cos(a)] = 1;
    bare[a] = eps * t;
    back[t] = a;
  }
  Matrix3 r1;
  for (std::size_t i = 0; i < 3; ++i) {
    for (std::size_t j = 0; j < 3; ++j) {
      require_bare_angles(r[i][j], angles);
      const ex series = r[i][j]
                            .subs(functions, GiNaC::subs_options::no_pattern)
                            .subs(bare, GiNaC::subs_options::no_pattern)
                            .expand();
      r1[i][j] = (series.coeff(eps, 0) + series.coeff(eps, 1)).subs(back).expand();
    }
  }
  return r1;
}

MatrixClaims prove_first_order(const Matrix3& r, const Matrix3& r1,
                               const std::vector<GiNaC::symbol>& angles,
                               const trig::DecideOptions& options) {
  std::vector<IdentityGroup> groups{{"R1 = R at zero angles", {}}};
  for (std::size_t i = 0; i < 3; ++i) {
    for (std::size_t j = 0; j < 3; ++j) {
      groups.back().identities.push_back({"(R1 - R)_" + entry_name(i, j) + " = 0 at zero angles",
                                          at_zero(r1[i][j], angles), at_zero(r[i][j], angles)});
    }
  }
  for (const auto& a : angles) {
    const std::string d = "d" + a.get_name();
    groups.push_back({"dR1/" + d + " = dR/" + d + " at zero angles", {}});
    for (std::size_t i = 0; i < 3; ++i) {
      for (std::size_t j = 0; j < 3; ++j) {
        groups.back().identities.push_back(
            {"d(R1 - R)_" + entry_name(i, j) + "/" + d + " = 0 at zero angles",
             at_zero(r1[i][j].diff(a), angles), at_zero(r[i][j].diff(a), angles)});
      }
    }
  }
  return decide_claims(std::move(groups), options);
}

}  // namespace dc::methods
