#include "methods/modular_rotation.hpp"

#include <algorithm>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <utility>

namespace dc::methods {

namespace modular = trig::modular;
using cln::cl_MI;

namespace {

// The coordinate plane an elementary rotation turns, as (p, q) with
// M[p][p] = M[q][q] = cos, M[p][q] = sin, M[q][p] = -sin (see
// elementary_passive): x turns (y, z), y turns (z, x), z turns (x, y).
std::pair<std::size_t, std::size_t> rotation_plane(Axis axis) {
  switch (axis) {
    case Axis::x:
      return {1, 2};
    case Axis::y:
      return {2, 0};
    case Axis::z:
      return {0, 1};
  }
  throw std::logic_error("rotation_plane: invalid Axis");
}

ModularMatrix modular_identity(const modular::Field& field) {
  ModularMatrix m;
  for (std::size_t i = 0; i < 3; ++i) {
    for (std::size_t j = 0; j < 3; ++j) m[i][j] = i == j ? field.one() : field.zero();
  }
  return m;
}

// Smallest b with 2^b >= d (d >= 1).
unsigned ceil_log2(std::uint64_t d) {
  unsigned b = 0;
  while (b < 64 && (std::uint64_t{1} << b) < d) ++b;
  return b;
}

// k * n, or UINT64_MAX (no bound known) where that overflows.
std::uint64_t saturated_product(std::uint64_t k, std::uint64_t n) {
  return n > UINT64_MAX / k ? UINT64_MAX : k * n;
}

unsigned probability_exponent(std::size_t prime_bits, std::uint64_t degree, int points) {
  if (degree == UINT64_MAX) return 0;  // the degree bound overflowed: no claim
  // Per point a nonzero difference of degree d vanishes with probability at
  // most d/p < d/2^(bits-1); the points are independent.
  const std::int64_t per_point =
      static_cast<std::int64_t>(prime_bits) - 1 - static_cast<std::int64_t>(ceil_log2(degree));
  if (per_point <= 0) return 0;
  return static_cast<unsigned>(std::min<std::int64_t>(per_point * points, 100));
}

// (cos u, sin u) with t = tan(u/2) for every t: cos u = (1 - t^2)/(1 + t^2),
// sin u = 2t/(1 + t^2), as unit_point_from_t computes them, but with one
// inversion for all denominators (Montgomery's trick: prefix products, one
// inverse, then back). Inverting each 1 + t^2 would dominate a chain of 10^5
// rotations. Checks cos^2 + sin^2 = 1 for each point.
std::vector<modular::UnitPoint> unit_points(const modular::Field& field,
                                            const std::vector<cl_MI>& ts) {
  std::vector<cl_MI> prefix;  // prefix[k] = d_0 * ... * d_{k-1}, d = 1 + t^2
  prefix.reserve(ts.size() + 1);
  prefix.push_back(field.one());
  for (const cl_MI& t : ts) prefix.push_back(prefix.back() * (field.one() + t * t));
  const std::optional<cl_MI> inverse_all = field.inverse(prefix.back());
  // p = 3 (mod 4): -1 is not a square, so no 1 + t^2 vanishes.
  if (!inverse_all) throw std::logic_error("unit_points: 1 + t^2 = 0 mod p");
  std::vector<modular::UnitPoint> points(ts.size(), {field.zero(), field.zero()});
  cl_MI suffix_inverse = *inverse_all;  // 1/(d_0 * ... * d_k) going down
  for (std::size_t k = ts.size(); k-- > 0;) {
    const cl_MI t_squared = ts[k] * ts[k];
    const cl_MI inverse_d = suffix_inverse * prefix[k];
    suffix_inverse = suffix_inverse * (field.one() + t_squared);
    points[k] = {(field.one() - t_squared) * inverse_d, (ts[k] + ts[k]) * inverse_d};
    if (points[k].cos * points[k].cos + points[k].sin * points[k].sin != field.one()) {
      throw std::logic_error("unit_points: cos^2 + sin^2 != 1");
    }
  }
  return points;
}

std::string entry_name(const char* matrix, std::size_t i, std::size_t j) {
  return std::string(matrix) + "_" + std::to_string(i + 1) + std::to_string(j + 1);
}

}  // namespace

ModularMatrix evaluate_modular(const AngleChain& chain, const modular::Field& field,
                               std::span<const modular::UnitPoint> points) {
  if (chain.angle_of.size() != chain.axes.size()) {
    throw std::invalid_argument("evaluate_modular: one angle index per rotation is needed");
  }
  if (points.size() != chain.angle_count) {
    throw std::invalid_argument("evaluate_modular: one point per angle is needed");
  }
  ModularMatrix r = modular_identity(field);
  for (std::size_t k = 0; k < chain.axes.size(); ++k) {
    if (chain.angle_of[k] >= chain.angle_count) {
      throw std::invalid_argument("evaluate_modular: angle index out of range");
    }
    const auto [p, q] = rotation_plane(chain.axes[k]);
    const cl_MI& c = points[chain.angle_of[k]].cos;
    const cl_MI& s = points[chain.angle_of[k]].sin;
    if (chain.convention == Convention::intrinsic) {
      // R <- M*R mixes rows p and q.
      for (std::size_t j = 0; j < 3; ++j) {
        const cl_MI rp = r[p][j];
        const cl_MI rq = r[q][j];
        r[p][j] = c * rp + s * rq;
        r[q][j] = c * rq - s * rp;
      }
    } else {
      // R <- R*M mixes columns p and q.
      for (std::size_t i = 0; i < 3; ++i) {
        const cl_MI rp = r[i][p];
        const cl_MI rq = r[i][q];
        r[i][p] = c * rp - s * rq;
        r[i][q] = s * rp + c * rq;
      }
    }
  }
  return r;
}

bool ModularOrthogonality::all_hold() const {
  return std::all_of(claims.begin(), claims.end(), [](const ModularClaim& c) {
    return c.outcome == ModularOutcome::holds_at_all_points;
  });
}

ModularOrthogonality check_orthogonal_modular(const ModularMatrixFunction& matrix,
                                              const ModularOptions& options) {
  if (options.points < 1) throw std::invalid_argument("check_orthogonal_modular: points < 1");
  if (!matrix.evaluate) throw std::invalid_argument("check_orthogonal_modular: no matrix");

  modular::DeterministicRng rng(options.seed);
  const auto prime = modular::choose_prime(rng, {}, options.prime_bits);
  if (!prime) throw std::runtime_error("check_orthogonal_modular: no prime found");
  const modular::Field field(*prime);

  // Clearing the denominators (1 + t^2)^e of a degree-e trig polynomial
  // leaves a polynomial of degree 2e in t: R*R^T - I has trig degree 2n,
  // det(R) - 1 has 3n.
  const std::uint64_t n = std::max<std::uint64_t>(matrix.entry_degree, 1);
  ModularClaim gram{"R*R^T = I", ModularOutcome::holds_at_all_points, 0, saturated_product(4, n), 0,
                    {}};
  ModularClaim det{
      "det(R) = 1", ModularOutcome::holds_at_all_points, 0, saturated_product(6, n), 0, {}};

  std::vector<cl_MI> ts(matrix.angle_count, field.zero());
  for (int point = 1; point <= options.points; ++point) {
    for (cl_MI& t : ts) t = field.random_element(rng);
    const ModularMatrix r = matrix.evaluate(field, unit_points(field, ts));
    const std::string where = " at point " + std::to_string(point) + " of " +
                              std::to_string(options.points) + " (mod a " +
                              std::to_string(field.bits()) + "-bit prime)";

    if (gram.outcome == ModularOutcome::holds_at_all_points) {
      ++gram.points_tested;
      for (std::size_t i = 0; i < 3 && gram.detail.empty(); ++i) {
        for (std::size_t j = 0; j < 3 && gram.detail.empty(); ++j) {
          const cl_MI entry = r[i][0] * r[j][0] + r[i][1] * r[j][1] + r[i][2] * r[j][2];
          const cl_MI expected = i == j ? field.one() : field.zero();
          if (entry != expected) {
            gram.outcome = ModularOutcome::refuted;
            gram.detail = entry_name("(R*R^T)", i, j) + " is not " + (i == j ? "1" : "0") + where;
          }
        }
      }
    }
    if (det.outcome == ModularOutcome::holds_at_all_points) {
      ++det.points_tested;
      const cl_MI value = r[0][0] * (r[1][1] * r[2][2] - r[1][2] * r[2][1]) -
                          r[0][1] * (r[1][0] * r[2][2] - r[1][2] * r[2][0]) +
                          r[0][2] * (r[1][0] * r[2][1] - r[1][1] * r[2][0]);
      if (value != field.one()) {
        det.outcome = ModularOutcome::refuted;
        det.detail = "det(R) is not 1" + where;
      }
    }
  }
  for (ModularClaim* claim : {&gram, &det}) {
    if (claim->outcome == ModularOutcome::holds_at_all_points) {
      claim->probability_exponent =
          probability_exponent(field.bits(), claim->degree_bound, claim->points_tested);
    }
  }
  ModularOrthogonality result;
  result.prime_bits = field.bits();
  result.points = options.points;
  result.claims.push_back(std::move(gram));
  result.claims.push_back(std::move(det));
  return result;
}

ModularOrthogonality check_orthogonal_modular(const AngleChain& chain,
                                              const ModularOptions& options) {
  ModularMatrixFunction matrix;
  matrix.angle_count = chain.angle_count;
  matrix.entry_degree = chain.axes.size();
  matrix.evaluate = [&chain](const modular::Field& field,
                             std::span<const modular::UnitPoint> points) {
    return evaluate_modular(chain, field, points);
  };
  return check_orthogonal_modular(matrix, options);
}

}  // namespace dc::methods
