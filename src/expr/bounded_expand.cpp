#include "expr/bounded_expand.hpp"

#include <algorithm>
#include <cmath>
#include <unordered_map>
#include <utility>

namespace dc::expr {
namespace {

// Far above any limit, and far below overflow of a double.
constexpr double saturated = 1e300;

double capped(double v) { return std::min(v, saturated); }

// Monomials of degree n in b variables, C(b + n - 1, n) = C(n + k, k) with
// k = b - 1, as the product of (n + i) / i for i = 1..k: each partial
// product is itself a binomial coefficient, so exact while under 2^53, and
// it passes `saturated` within about a thousand steps, where it stops.
double monomials(double b, double n) {
  if (b <= 1 || n == 0) return 1;
  const double k = std::min(b - 1, n);  // C(n + k', k') is symmetric
  const double top = b - 1 + n;
  double count = 1;
  for (double i = 1; i <= k; ++i) {
    count = count * (top - k + i) / i;
    if (count >= saturated) return saturated;
  }
  return std::ceil(count);
}

class Bounder {
 public:
  double bound(const GiNaC::ex& e) {
    const GiNaC::basic* key = &GiNaC::ex_to<GiNaC::basic>(e);
    if (auto it = memo_.find(key); it != memo_.end()) return it->second.second;
    const double b = node_bound(e);
    largest_ = std::max(largest_, b);
    memo_.emplace(key, std::make_pair(e, b));
    return b;
  }
  [[nodiscard]] double largest() const { return largest_; }

 private:
  double node_bound(const GiNaC::ex& e) {
    if (GiNaC::is_a<GiNaC::add>(e)) {
      double sum = 0;
      for (std::size_t i = 0; i < e.nops(); ++i) sum = capped(sum + bound(e.op(i)));
      return sum;
    }
    if (GiNaC::is_a<GiNaC::mul>(e)) {
      double product = 1;
      for (std::size_t i = 0; i < e.nops(); ++i) product = capped(product * bound(e.op(i)));
      return product;
    }
    if (GiNaC::is_a<GiNaC::power>(e)) {
      const double base = bound(e.op(0));
      const GiNaC::ex& exponent = e.op(1);
      if (GiNaC::is_a<GiNaC::numeric>(exponent) &&
          GiNaC::ex_to<GiNaC::numeric>(exponent).is_rational()) {
        // Bounded by the next integer up from |exponent|: GiNaC may split
        // (a + b)^(5/2) into (a + b)^2 * sqrt(a + b); a negative power is
        // over-counted (GiNaC 1.8 keeps (a + b)^-4), safe should a later
        // GiNaC expand it.
        const double n = std::ceil(std::abs(GiNaC::ex_to<GiNaC::numeric>(exponent).to_double()));
        return monomials(base, n);
      }
      return 1;
    }
    // Symbols, numbers, constants, and functions (their arguments stay).
    return 1;
  }

  // Holds each node so that a temporary's address is not reused.
  std::unordered_map<const GiNaC::basic*, std::pair<GiNaC::ex, double>> memo_;
  double largest_ = 0;
};

}  // namespace

double expanded_terms_bound(const GiNaC::ex& e) {
  Bounder b;
  (void)b.bound(e);
  return b.largest();
}

std::optional<GiNaC::ex> bounded_expand(const GiNaC::ex& e, double max_terms) {
  if (expanded_terms_bound(e) > max_terms) return std::nullopt;
  return e.expand();
}

GiNaC::ex expand_or_keep(const GiNaC::ex& e, double max_terms) {
  return bounded_expand(e, max_terms).value_or(e);
}

}  // namespace dc::expr
