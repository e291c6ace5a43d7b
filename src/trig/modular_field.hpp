#pragma once
// Arithmetic in Z/pZ for the independent modular check (docs/architecture.md, "The kernel's
// mathematics"): the field, a deterministic random source, square roots of rational radicands as a
// consistent ring homomorphism, and formal Gaussian numbers a + b*i (i^2 = -1) that carry
// e^{i*theta}. Shares no code with the normal form.
//
// Every prime used here is p = 3 (mod 4), so -1 is not a square: 1 + t^2 never
// vanishes, and a + b*i is zero only when a = b = 0 (Z/pZ[i] is the field of
// p^2 elements).

#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <random>
#include <span>
#include <vector>

#include <cln/integer.h>
#include <cln/modinteger.h>
#include <cln/rational.h>

namespace dc::trig::modular {

/// A seeded pseudo-random source (std::mt19937_64): the same seed gives the
/// same sequence on every platform, so modular checks are reproducible.
class DeterministicRng {
 public:
  explicit DeterministicRng(std::uint64_t seed) : engine_(seed) {}

  /// The next 64 random bits.
  std::uint64_t next_word() { return engine_(); }
  /// A uniform integer in [0, 2^bits).
  cln::cl_I random_bits(std::size_t bits);
  /// An integer in [0, bound), bound > 0 (throws std::invalid_argument
  /// otherwise); the bias is below 2^-64.
  cln::cl_I random_below(const cln::cl_I& bound);

 private:
  std::mt19937_64 engine_;
};

/// Z/pZ for a probable prime p = 3 (mod 4).
class Field {
 public:
  /// Throws std::invalid_argument unless `prime` is a probable prime with
  /// prime = 3 (mod 4).
  explicit Field(const cln::cl_I& prime);

  [[nodiscard]] const cln::cl_I& prime() const { return prime_; }
  [[nodiscard]] const cln::cl_modint_ring& ring() const { return ring_; }
  /// Bit length of p.
  [[nodiscard]] std::size_t bits() const;

  [[nodiscard]] cln::cl_MI zero() const { return ring_->zero(); }
  [[nodiscard]] cln::cl_MI one() const { return ring_->one(); }
  /// The image of an integer.
  [[nodiscard]] cln::cl_MI from_integer(const cln::cl_I& n) const { return ring_->canonhom(n); }
  /// The image of a rational; nullopt when p divides its denominator.
  [[nodiscard]] std::optional<cln::cl_MI> from_rational(const cln::cl_RA& q) const;
  /// The least non-negative representative.
  [[nodiscard]] cln::cl_I representative(const cln::cl_MI& a) const { return ring_->retract(a); }

  /// 1/a; nullopt when a = 0.
  [[nodiscard]] std::optional<cln::cl_MI> inverse(const cln::cl_MI& a) const;
  /// a^n for any integer n by binary powering (a^0 = 1); nullopt when a = 0
  /// and n < 0.
  [[nodiscard]] std::optional<cln::cl_MI> power(const cln::cl_MI& a, const cln::cl_I& n) const;
  /// A square root of a, a^((p+1)/4), checked by squaring; nullopt when a is
  /// not a square mod p.
  [[nodiscard]] std::optional<cln::cl_MI> square_root(const cln::cl_MI& a) const;

  /// A uniformly random element.
  [[nodiscard]] cln::cl_MI random_element(DeterministicRng& rng) const;

 private:
  cln::cl_I prime_;
  cln::cl_modint_ring ring_;
};

/// A formal Gaussian number re + im*i with i^2 = -1 over Z/pZ. Both parts
/// must belong to the same field's ring.
struct Gaussian {
  cln::cl_MI re;
  cln::cl_MI im;
};

[[nodiscard]] Gaussian multiply(const Gaussian& a, const Gaussian& b);
[[nodiscard]] Gaussian square(const Gaussian& a);
[[nodiscard]] Gaussian conjugate(const Gaussian& a);
/// 1/a = conj(a)/(re^2 + im^2); nullopt only when a = 0 (p = 3 mod 4).
[[nodiscard]] std::optional<Gaussian> inverse(const Field& field, const Gaussian& a);
/// a^n for any integer n by binary powering (log2|n| squarings, so n may
/// have thousands of digits); nullopt when a = 0 and n < 0.
[[nodiscard]] std::optional<Gaussian> power(const Field& field, const Gaussian& a,
                                            const cln::cl_I& n);

/// A point (cos u, sin u) on the unit circle, cos^2 + sin^2 = 1 exactly.
struct UnitPoint {
  cln::cl_MI cos;
  cln::cl_MI sin;
};

/// The point with t = tan(u/2): cos u = (1 - t^2)/(1 + t^2),
/// sin u = 2t/(1 + t^2). Always defined because -1 is not a square mod p.
[[nodiscard]] UnitPoint unit_point_from_t(const Field& field, const cln::cl_MI& t);
/// unit_point_from_t for many t at once, with a single field inversion
/// (Montgomery's trick: 3 multiplications per point instead of an inversion,
/// which costs as much as ten multiplications).
[[nodiscard]] std::vector<UnitPoint> unit_points_from_t(const Field& field,
                                                        std::span<const cln::cl_MI> ts);
/// cos u + i*sin u, that is e^{iu}, for that point.
[[nodiscard]] inline Gaussian as_gaussian(const UnitPoint& point) {
  return Gaussian{point.cos, point.sin};
}

/// A prime factor q with its multiplicity.
struct PrimePower {
  cln::cl_I prime;
  std::uint64_t exponent = 0;
};

/// Factors n >= 1 by trial division by the primes below 2^16, in increasing
/// order of the primes. A cofactor left over is accepted as one more prime
/// when it is below 2^32 (then it is certainly prime) or is a probable prime
/// that is not a perfect square; otherwise the result is nullopt (a huge
/// radicand with no small factor). Throws std::invalid_argument for n < 1.
[[nodiscard]] std::optional<std::vector<PrimePower>> factor_by_trial_division(const cln::cl_I& n);

/// cln::isprobprime(n) for n > 0, the same predicate (trial division to 67,
/// then the strong test to CLN's 50 bases), computed in 128-bit Montgomery
/// arithmetic for 2^64 <= n < 2^128 (CLN's general code spent most of a
/// `verify` there); other sizes go to CLN. Tested against CLN.
[[nodiscard]] bool probable_prime(const cln::cl_I& n);

/// How many times this thread has called probable_prime: the tests show
/// with it that a claim's modular check tests no prime.
[[nodiscard]] std::uint64_t probable_prime_calls();

/// Chooses a probable prime p = 3 (mod 4), of at least `min_bits` bits,
/// for which every q in `must_be_squares` (primes, e.g. from
/// factor_by_trial_division; duplicates are ignored) is a nonzero square mod
/// p. The residues of p
/// mod each q are fixed by the Chinese remainder theorem and quadratic
/// reciprocity, so the number of primes q does not matter; the result is
/// verified with the Jacobi symbol. Deterministic in `rng`. nullopt when the
/// product of the q is over 1024 bits, or no prime was found in 100000
/// tries (which happens only when some q is not a prime).
[[nodiscard]] std::optional<cln::cl_I> choose_prime(DeterministicRng& rng,
                                                    std::span<const cln::cl_I> must_be_squares,
                                                    std::size_t min_bits = 127);

/// Images of square roots of positive rationals forming one ring
/// homomorphism Q(sqrt q1, sqrt q2, ...) -> Z/pZ: one root r_q is fixed per
/// prime q and sqrt(n) for n = prod q^e maps to prod q^floor(e/2) * prod_{e
/// odd} r_q, so sqrt(2)*sqrt(3) and sqrt(6) have the same image.
class SquareRoots {
 public:
  /// Roots of each prime in `primes`; nullopt when one is not a square mod p.
  static std::optional<SquareRoots> create(const Field& field, std::span<const cln::cl_I> primes);

  /// The image of sqrt(q) for a prime given to create(); throws
  /// std::out_of_range for another prime.
  [[nodiscard]] const cln::cl_MI& root_of_prime(const cln::cl_I& q) const;
  /// The image of sqrt(n) for n given by its factorization, every prime of
  /// odd multiplicity having been given to create() (std::out_of_range
  /// otherwise).
  [[nodiscard]] cln::cl_MI root_of_factored(const Field& field,
                                            std::span<const PrimePower> factors) const;

 private:
  std::map<cln::cl_I, cln::cl_MI> roots_;
};

}  // namespace dc::trig::modular
