#pragma once
// Sparse polynomials in cos(u), sin(u) of base angles u and in free variables
// (bare symbols, pi), with Surd coefficients, kept reduced modulo
// sin(u)^2 + cos(u)^2 - 1: every monomial has sin(u) to the power 0 or 1.
// Those relations form a Groebner basis, so the reduced form is unique.

#include <cstddef>
#include <cstdint>
#include <span>
#include <utility>
#include <vector>

#include "trig/budget.hpp"
#include "trig/surd.hpp"

namespace dc::trig {

/// Exponents, one word per variable slot. The first `angles` slots of a ring
/// are base angles, stored as (cos exponent << 1) | sin exponent; the rest
/// are free variables, stored as their exponent.
using Monomial = std::vector<std::uint32_t>;
/// A monomial's exponents as stored in its polynomial.
using MonomialView = std::span<const std::uint32_t>;

/// The shape of a polynomial ring: how many angle slots and free slots.
struct PolyRing {
  std::size_t angles = 0;
  std::size_t free_variables = 0;
  [[nodiscard]] std::size_t slots() const { return angles + free_variables; }
  friend bool operator==(const PolyRing&, const PolyRing&) = default;
};

class TrigPoly {
 public:
  /// One term, as iteration yields it: `for (const auto& [m, c] : p.terms())`.
  struct Term {
    MonomialView monomial;
    const Surd& coefficient;
  };

  /// The nonzero terms, in the order they were first added.
  class TermRange {
   public:
    class iterator {
     public:
      iterator(const TrigPoly* p, std::size_t k) : p_(p), k_(k) { skip_cancelled(); }
      Term operator*() const { return {p_->monomial_at(k_), p_->coefficients_[k_]}; }
      iterator& operator++() {
        ++k_;
        skip_cancelled();
        return *this;
      }
      friend bool operator==(const iterator& a, const iterator& b) { return a.k_ == b.k_; }

     private:
      void skip_cancelled() {
        while (k_ < p_->coefficients_.size() && p_->coefficients_[k_].is_zero()) ++k_;
      }
      const TrigPoly* p_;
      std::size_t k_;
    };
    explicit TermRange(const TrigPoly* p) : p_(p) {}
    [[nodiscard]] iterator begin() const { return {p_, 0}; }
    [[nodiscard]] iterator end() const { return {p_, p_->coefficients_.size()}; }

   private:
    const TrigPoly* p_;
  };

  explicit TrigPoly(PolyRing ring) : ring_(ring) {}
  static TrigPoly constant(PolyRing ring, const Surd& value);
  static TrigPoly cos_of(PolyRing ring, std::size_t angle);
  static TrigPoly sin_of(PolyRing ring, std::size_t angle);
  static TrigPoly free_variable(PolyRing ring, std::size_t index);

  [[nodiscard]] const PolyRing& ring() const { return ring_; }
  [[nodiscard]] bool is_zero() const { return live_ == 0; }
  [[nodiscard]] std::size_t size() const { return live_; }
  [[nodiscard]] TermRange terms() const { return TermRange(this); }
  /// The value if the polynomial is a constant.
  [[nodiscard]] bool is_constant() const;
  [[nodiscard]] Surd constant_value() const;
  /// True for the constant 1 (the denominator of every polynomial).
  [[nodiscard]] bool is_one() const;

  TrigPoly& operator+=(const TrigPoly& other);
  TrigPoly& operator-=(const TrigPoly& other);
  [[nodiscard]] TrigPoly operator-() const;
  friend bool operator==(const TrigPoly& a, const TrigPoly& b);

  /// Adds `coefficient * monomial`, dropping the term if it cancels.
  /// `monomial` has ring().slots() words.
  void add_term(MonomialView monomial, const Surd& coefficient);
  /// The same, moving the coefficient in when the monomial is new.
  void add_term(MonomialView monomial, Surd&& coefficient);
  /// Room for `terms` terms without rehashing.
  void reserve(std::size_t terms);

 private:
  // Both add_term overloads: copies or moves `coefficient` in when the term is new.
  template <typename Coefficient>
  void add_or_set(MonomialView monomial, Coefficient&& coefficient);

  // Terms live in flat arrays (no allocation per term): term k has the
  // exponents exponents_[k*slots, (k+1)*slots) and coefficients_[k]. A term
  // that cancels keeps its place with a zero coefficient, so positions stay
  // valid; compact() drops such terms when they are many. Small polynomials
  // (most factors met while converting) are searched linearly; larger ones
  // get an open-addressing index (term number + 1, 0 for an empty bucket)
  // over the hashes of their monomials.
  [[nodiscard]] MonomialView monomial_at(std::size_t k) const {
    return {exponents_.data() + k * ring_.slots(), ring_.slots()};
  }
  /// The position of the term with this monomial, appending a zero term if none.
  std::size_t find_or_append(MonomialView monomial);
  [[nodiscard]] std::size_t find(MonomialView monomial) const;
  [[nodiscard]] bool has_monomial(std::size_t k, MonomialView monomial) const;
  void rebuild_index(std::size_t buckets);
  void note_cancelled();
  void compact();

  PolyRing ring_;
  std::size_t live_ = 0;
  std::vector<std::uint32_t> exponents_;
  std::vector<Surd> coefficients_;
  std::vector<std::uint64_t> hashes_;
  std::vector<std::uint32_t> index_;
};

/// The reduced product. Charges the budget before multiplying.
[[nodiscard]] TrigPoly multiply(const TrigPoly& a, const TrigPoly& b, Budget& budget);
/// The work units multiply(a, b) charges, for callers that skip a product
/// whose result they know (1 * 1) but must charge the same.
[[nodiscard]] std::uint64_t product_cost(const TrigPoly& a, const TrigPoly& b);
/// base^n for n >= 0 by repeated squaring.
[[nodiscard]] TrigPoly power(const TrigPoly& base, const cln::cl_I& n, Budget& budget);

/// a + i b, for e^{i angle} = cos(angle) + i sin(angle).
struct ComplexTrigPoly {
  TrigPoly re;
  TrigPoly im;
};
[[nodiscard]] ComplexTrigPoly multiply(const ComplexTrigPoly& a, const ComplexTrigPoly& b,
                                       Budget& budget);
[[nodiscard]] ComplexTrigPoly power(const ComplexTrigPoly& base, const cln::cl_I& n,
                                    Budget& budget);

}  // namespace dc::trig
