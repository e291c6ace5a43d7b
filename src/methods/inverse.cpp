#include "methods/inverse.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "trig/normal_form.hpp"

namespace dc::methods {
namespace {

using GiNaC::ex;

// +1 or -1 when e = sign * form identically, else 0. Both are reduced
// polynomials over the bare angles (normal forms), so comparing the expanded
// difference is exact; it only finds the structure, the kernel then decides
// every claim made from it.
int sign_match(const ex& e, const ex& form) {
  if ((e - form).expand().is_zero()) return 1;
  if ((e + form).expand().is_zero()) return -1;
  return 0;
}

std::string entry_label(std::size_t row, std::size_t column) {
  return "a" + std::to_string(row + 1) + std::to_string(column + 1);
}

// The claim a_ij = sign * form; the statement names the entry only (the
// caller prints the form, which needs the symbol table).
MatrixIdentity entry_claim(const Matrix3& r, const EntryRef& e, const ex& form) {
  return {entry_label(e.row, e.column), r[e.row][e.column], e.sign * form};
}

// The entry (row, column) with r = sign * form, searching `cells`.
std::optional<EntryRef> find_entry(const Matrix3& r,
                                   const std::vector<std::pair<std::size_t, std::size_t>>& cells,
                                   const ex& form) {
  for (const auto& [i, j] : cells) {
    if (const int s = sign_match(r[i][j], form); s != 0) return EntryRef{s, i, j};
  }
  return std::nullopt;
}

struct Reading {
  AngleRecovery recovery;
  std::vector<std::pair<EntryRef, ex>> used;  ///< the entries read, with their forms
};

// In `cells` (the two other entries of the middle entry's row or column),
// finds the angle among `candidates` whose sine and cosine times `factor`
// they are, and the atan2 formula for it.
Reading read_angle(const Matrix3& r, const std::vector<std::pair<std::size_t, std::size_t>>& cells,
                   const ex& factor, const std::array<GiNaC::symbol, 3>& angles,
                   const std::array<std::size_t, 2>& candidates) {
  for (const std::size_t k : candidates) {
    const ex sine = factor * GiNaC::sin(angles[k]);
    const ex cosine = factor * GiNaC::cos(angles[k]);
    const auto y = find_entry(r, cells, sine);
    const auto x = find_entry(r, cells, cosine);
    if (y && x) {
      return {AngleRecovery{k, InverseFunction::atan2, *y, *x}, {{*y, sine}, {*x, cosine}}};
    }
  }
  throw std::logic_error("derive_inverse: no angle found in the middle entry's row or column");
}

ex normal(const ex& e, const trig::DecideOptions& options) {
  trig::Budget budget(options.work_units);
  return trig::simplify(e, budget);
}

GimbalCase gimbal_case(const Matrix3& r, const std::array<GiNaC::symbol, 3>& angles,
                       const EntryRef& middle, const ex& value,
                       const trig::DecideOptions& options) {
  const GiNaC::exmap at{{angles[1], value}};
  Matrix3 locked;
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = 0; j < 3; ++j) locked[i][j] = normal(r[i][j].subs(at), options);
  std::vector<std::pair<std::size_t, std::size_t>> block;
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = 0; j < 3; ++j)
      if (i != middle.row && j != middle.column) block.emplace_back(i, j);
  for (const int s : {1, -1}) {
    const ex combination = angles[0] + s * angles[2];
    const ex sine = normal(GiNaC::sin(combination), options);
    const ex cosine = normal(GiNaC::cos(combination), options);
    const auto y = find_entry(locked, block, sine);
    const auto x = find_entry(locked, block, cosine);
    if (!y || !x) continue;
    GimbalCase g;
    g.middle_value = value;
    g.sign_of_last = s;
    g.y = *y;
    g.x = *x;
    Matrix3 unlocked;  // R at the middle value, the angles not yet substituted
    for (std::size_t i = 0; i < 3; ++i)
      for (std::size_t j = 0; j < 3; ++j) unlocked[i][j] = r[i][j].subs(at);
    IdentityGroup entries{"the entries of the combination", {}};
    entries.identities.push_back({entry_label(y->row, y->column), unlocked[y->row][y->column],
                                  y->sign * GiNaC::sin(combination)});
    entries.identities.push_back({entry_label(x->row, x->column), unlocked[x->row][x->column],
                                  x->sign * GiNaC::cos(combination)});
    g.entries = decide_claims({std::move(entries)}, options);
    const GiNaC::symbol t("t");
    const GiNaC::exmap shift{{angles[0], angles[0] + t}, {angles[2], angles[2] - s * t}};
    IdentityGroup invariance{"R unchanged by the shift", {}};
    for (std::size_t i = 0; i < 3; ++i) {
      for (std::size_t j = 0; j < 3; ++j) {
        invariance.identities.push_back(
            {entry_label(i, j), unlocked[i][j].subs(shift), unlocked[i][j]});
      }
    }
    g.invariance = decide_claims({std::move(invariance)}, options);
    return g;
  }
  throw std::logic_error("derive_inverse: no combination of the outer angles at gimbal lock");
}

double value_of(const EntryRef& e, const NumericMatrix& m) {
  return static_cast<double>(e.sign) * m[e.row][e.column];
}

}  // namespace

trig::Verdict InverseFormulas::verdict() const {
  std::vector<trig::Verdict> verdicts{structure.verdict()};
  for (const auto& g : gimbal) {
    verdicts.push_back(g.entries.verdict());
    verdicts.push_back(g.invariance.verdict());
  }
  return trig::combine(verdicts);
}

InverseFormulas derive_inverse(const Matrix3& r, const std::array<GiNaC::symbol, 3>& angles,
                               SequenceKind kind, const trig::DecideOptions& options) {
  if (kind == SequenceKind::other) {
    throw std::invalid_argument(
        "inverse formulas need three rotations with consecutive axes distinct");
  }
  if (angles[0].is_equal(angles[1]) || angles[1].is_equal(angles[2]) ||
      angles[0].is_equal(angles[2])) {
    throw std::invalid_argument("inverse formulas need three different angles");
  }
  const bool tait_bryan = kind == SequenceKind::tait_bryan;
  const ex middle = angles[1];
  // Tait-Bryan: one entry is +-sin(middle), its row and column carry
  // cos(middle). Proper Euler: one entry is cos(middle), the others sin(middle).
  const ex middle_form = tait_bryan ? GiNaC::sin(middle) : GiNaC::cos(middle);
  const ex factor = tait_bryan ? GiNaC::cos(middle) : GiNaC::sin(middle);
  std::vector<std::pair<std::size_t, std::size_t>> all;
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = 0; j < 3; ++j) all.emplace_back(i, j);
  const auto found = find_entry(r, all, middle_form);
  if (!found)
    throw std::logic_error("derive_inverse: no entry is +-sin or cos of the middle angle");
  const EntryRef m = *found;

  std::vector<std::pair<std::size_t, std::size_t>> row, column;
  for (std::size_t k = 0; k < 3; ++k) {
    if (k != m.column) row.emplace_back(m.row, k);
    if (k != m.row) column.emplace_back(k, m.column);
  }
  const Reading from_row = read_angle(r, row, factor, angles, {0, 2});
  const std::size_t other = from_row.recovery.rotation == 0 ? 2 : 0;
  const Reading from_column = read_angle(r, column, factor, angles, {other, other});

  InverseFormulas f;
  f.kind = kind;
  for (std::size_t k = 0; k < 3; ++k) f.names[k] = angles[k].get_name();
  f.recovery = {
      AngleRecovery{1, tait_bryan ? InverseFunction::asin : InverseFunction::acos, m, std::nullopt},
      from_row.recovery, from_column.recovery};
  IdentityGroup structure{"the entries the formulas read", {entry_claim(r, m, middle_form)}};
  for (const auto* reading : {&from_row, &from_column}) {
    for (const auto& [e, form] : reading->used)
      structure.identities.push_back(entry_claim(r, e, form));
  }
  f.structure = decide_claims({std::move(structure)}, options);
  const std::array<ex, 2> ends = tait_bryan ? std::array<ex, 2>{GiNaC::Pi / 2, -GiNaC::Pi / 2}
                                            : std::array<ex, 2>{ex(0), GiNaC::Pi};
  for (const ex& end : ends) f.gimbal.push_back(gimbal_case(r, angles, m, end, options));
  return f;
}

std::string entry_text(const EntryRef& e) {
  return (e.sign < 0 ? "-" : "") + entry_label(e.row, e.column);
}

std::string formula_text(const AngleRecovery& r) {
  switch (r.function) {
    case InverseFunction::asin:
      return "asin(" + entry_text(r.first) + ")";
    case InverseFunction::acos:
      return "acos(" + entry_text(r.first) + ")";
    case InverseFunction::atan2:
      return "atan2(" + entry_text(r.first) + ", " + entry_text(r.second.value()) + ")";
  }
  throw std::logic_error("formula_text: invalid InverseFunction");
}

std::string gimbal_condition(const InverseFormulas& f, const GimbalCase& g) {
  const ex& v = g.middle_value;
  const std::string degrees = v.is_zero()                  ? "0deg"
                              : v.is_equal(GiNaC::Pi)      ? "180deg"
                              : v.is_equal(GiNaC::Pi / 2)  ? "90deg"
                              : v.is_equal(-GiNaC::Pi / 2) ? "-90deg"
                                                           : "?";
  return f.names[1] + " = " + degrees;
}

std::string gimbal_combination(const InverseFormulas& f, const GimbalCase& g) {
  return f.names[0] + (g.sign_of_last > 0 ? " + " : " - ") + f.names[2];
}

std::string middle_domain(const InverseFormulas& f) {
  return f.kind == SequenceKind::tait_bryan ? "-90deg < " + f.names[1] + " < 90deg"
                                            : "0deg < " + f.names[1] + " < 180deg";
}

std::array<double, 3> recover_angles(const InverseFormulas& f, const NumericMatrix& m) {
  std::array<double, 3> angles{};
  for (const AngleRecovery& r : f.recovery) {
    const double first = value_of(r.first, m);
    switch (r.function) {
      case InverseFunction::asin:
        angles[r.rotation] = std::asin(std::clamp(first, -1.0, 1.0));
        break;
      case InverseFunction::acos:
        angles[r.rotation] = std::acos(std::clamp(first, -1.0, 1.0));
        break;
      case InverseFunction::atan2:
        angles[r.rotation] = std::atan2(first, value_of(r.second.value(), m));
        break;
    }
  }
  return angles;
}

double recover_combination(const GimbalCase& g, const NumericMatrix& m) {
  return std::atan2(value_of(g.y, m), value_of(g.x, m));
}

}  // namespace dc::methods
