#include "trig/modular_field.hpp"

#include <algorithm>
#include <array>
#include <stdexcept>

#include <cln/numtheory.h>

namespace dc::trig::modular {
namespace {

constexpr std::uint32_t trial_division_limit = 1u << 16;

// The primes below 2^16, by a sieve. A function-local constant: computed
// once on first use (thread-safe initialisation) and never modified.
const std::vector<std::uint32_t>& small_primes() {
  static const std::vector<std::uint32_t> primes = [] {
    std::vector<bool> composite(trial_division_limit, false);
    std::vector<std::uint32_t> found;
    for (std::uint32_t n = 2; n < trial_division_limit; ++n) {
      if (composite[n]) continue;
      found.push_back(n);
      for (std::uint64_t multiple = std::uint64_t{n} * n; multiple < trial_division_limit;
           multiple += n) {
        composite[static_cast<std::size_t>(multiple)] = true;
      }
    }
    return found;
  }();
  return primes;
}

cln::cl_I from_word(std::uint64_t word) { return cln::cl_I(static_cast<unsigned long long>(word)); }

// ---------------------------------------------------------------------------
// Primality of the moduli, 2^64 <= n < 2^128 (every prime choose_prime
// returns by default has 127 or 128 bits).
//
// cln::isprobprime(n) for such n is: n odd, no prime factor 3 ... 67 (trial
// division), and n a strong probable prime to the 50 bases 2, 3, 5, ..., 229
// (cl_miller_rabin_test(n, 50): base 2, then CLN's table of odd primes),
// error below 4^-50. probable_prime decides exactly that predicate, the same
// bases in the same order, in two-word Montgomery arithmetic instead of
// CLN's general modular integers: a prime search did some 12 million
// instructions per 127-bit prime in CLN, most of a whole `verify` of the
// paper. Other sizes go to cln::isprobprime itself.

__extension__ typedef unsigned __int128 u128;  // GCC and Clang; __extension__ for -Wpedantic

constexpr std::array<std::uint32_t, 50> miller_rabin_bases = {
    2,   3,   5,   7,   11,  13,  17,  19,  23,  29,  31,  37,  41,  43,  47,  53,  59,
    61,  67,  71,  73,  79,  83,  89,  97,  101, 103, 107, 109, 113, 127, 131, 137, 139,
    149, 151, 157, 163, 167, 173, 179, 181, 191, 193, 197, 199, 211, 223, 227, 229};
constexpr std::uint32_t trial_division_bound = 70;  // CLN's trialdivide_limit

// Z/nZ for odd n, 2^64 <= n < 2^128, in Montgomery form x*R mod n, R = 2^128.
class Montgomery {
 public:
  explicit Montgomery(u128 n) : n_(n) {
    // inverse = n^-1 mod 2^128 by Newton's iteration: n*n = 1 (mod 8), and
    // each step doubles the correct low bits (3, 6, ..., 192).
    u128 inverse = n;
    for (int step = 0; step < 6; ++step) inverse *= 2 - n * inverse;
    minus_inverse_ = 0 - inverse;
    one_ = (0 - n) % n;  // R mod n = (2^128 - n) mod n
    r_squared_ = one_;   // R^2 mod n by 128 doublings of R mod n
    for (int bit = 0; bit < 128; ++bit) r_squared_ = add(r_squared_, r_squared_);
  }

  [[nodiscard]] u128 one() const { return one_; }
  [[nodiscard]] u128 minus_one() const { return n_ - one_; }
  [[nodiscard]] u128 from(u128 a) const { return multiply(a % n_, r_squared_); }

  // a + b mod n for a, b < n.
  [[nodiscard]] u128 add(u128 a, u128 b) const {
    const u128 sum = a + b;
    const bool carry = sum < a;
    return (carry || sum >= n_) ? sum - n_ : sum;
  }

  // a*b/R mod n for a, b < n (REDC of the 256-bit product).
  [[nodiscard]] u128 multiply(u128 a, u128 b) const {
    u128 high = 0;
    u128 low = 0;
    wide_product(a, b, high, low);
    const u128 m = low * minus_inverse_;  // mod 2^128: low + m*n = 0 (mod R)
    u128 mn_high = 0;
    u128 mn_low = 0;
    wide_product(m, n_, mn_high, mn_low);
    // low + mn_low is 0 or R; it is R exactly when low != 0.
    const u128 carry_in = low != 0 ? 1 : 0;
    const u128 partial = high + mn_high;
    const bool carry1 = partial < high;
    const u128 t = partial + carry_in;
    const bool carry2 = t < partial;
    // (a*b + m*n)/R < 2n: one subtraction (mod 2^128 when it overflowed).
    return (carry1 || carry2 || t >= n_) ? t - n_ : t;
  }

  [[nodiscard]] u128 power(u128 base, u128 exponent) const {
    u128 result = one_;
    for (int bit = 127; bit >= 0; --bit) {
      result = multiply(result, result);
      if (((exponent >> bit) & 1) != 0) result = multiply(result, base);
    }
    return result;
  }

 private:
  static void wide_product(u128 a, u128 b, u128& high, u128& low) {
    const auto a0 = static_cast<std::uint64_t>(a);
    const auto a1 = static_cast<std::uint64_t>(a >> 64);
    const auto b0 = static_cast<std::uint64_t>(b);
    const auto b1 = static_cast<std::uint64_t>(b >> 64);
    const u128 p00 = static_cast<u128>(a0) * b0;
    const u128 p01 = static_cast<u128>(a0) * b1;
    const u128 p10 = static_cast<u128>(a1) * b0;
    const u128 p11 = static_cast<u128>(a1) * b1;
    const u128 middle =
        (p00 >> 64) + static_cast<std::uint64_t>(p01) + static_cast<std::uint64_t>(p10);
    low = (middle << 64) | static_cast<std::uint64_t>(p00);
    high = p11 + (p01 >> 64) + (p10 >> 64) + (middle >> 64);
  }

  u128 n_;
  u128 minus_inverse_ = 0;
  u128 one_ = 0;
  u128 r_squared_ = 0;
};

// The strong probable-prime test of odd n > 2^64 to each base, as CLN's
// cl_miller_rabin_test: n - 1 = 2^e * d with d odd; n passes for base a when
// a^d = 1 or a^(d*2^r) = -1 for some 0 <= r < e.
bool strong_probable_prime(u128 n) {
  const Montgomery field(n);
  u128 d = n - 1;
  int e = 0;
  while ((d & 1) == 0) {
    d >>= 1;
    ++e;
  }
  for (const std::uint32_t base : miller_rabin_bases) {
    u128 b = field.power(field.from(base), d);
    if (b == field.one() || b == field.minus_one()) continue;
    bool passed = false;
    for (int r = 1; r < e && !passed; ++r) {
      b = field.multiply(b, b);
      if (b == field.minus_one()) {
        passed = true;
      } else if (b == field.one()) {
        return false;  // a nontrivial square root of 1: n is composite
      }
    }
    if (!passed) return false;
  }
  return true;
}

}  // namespace

// The last n found prime in this thread is remembered (the predicate is a
// pure function of n), so that Field's own test of the prime choose_prime
// has just returned costs nothing.
namespace {
thread_local std::uint64_t calls_of_probable_prime = 0;
}  // namespace

std::uint64_t probable_prime_calls() { return calls_of_probable_prime; }

bool probable_prime(const cln::cl_I& n) {
  ++calls_of_probable_prime;
  const uintC bits = cln::integer_length(n);
  if (bits <= 64 || bits > 128 || cln::minusp(n)) return cln::isprobprime(n);
  const u128 value = (static_cast<u128>(cln::cl_I_to_UQ(cln::ldb(n, cln::cl_byte(64, 64)))) << 64) |
                     cln::cl_I_to_UQ(cln::ldb(n, cln::cl_byte(64, 0)));
  thread_local u128 last_prime = 0;  // 0: none yet (0 is never tested here)
  if (value == last_prime) return true;
  if ((value & 1) == 0) return false;
  for (const std::uint32_t p : miller_rabin_bases) {
    if (p == 2) continue;
    if (p > trial_division_bound) break;
    if (value % p == 0) return false;
  }
  if (!strong_probable_prime(value)) return false;
  last_prime = value;
  return true;
}

// ---------------------------------------------------------------------------
// DeterministicRng

cln::cl_I DeterministicRng::random_bits(std::size_t bits) {
  cln::cl_I result = 0;
  std::size_t have = 0;
  while (have < bits) {
    result = cln::ash(result, 64) + from_word(next_word());
    have += 64;
  }
  // Drop the surplus low bits so exactly `bits` random bits remain.
  return cln::ash(result, -static_cast<sintC>(have - bits));
}

cln::cl_I DeterministicRng::random_below(const cln::cl_I& bound) {
  if (bound <= 0) throw std::invalid_argument("random_below: bound must be positive");
  return cln::mod(random_bits(cln::integer_length(bound) + 64), bound);
}

// ---------------------------------------------------------------------------
// Field

Field::Field(const cln::cl_I& prime) : prime_(prime) {
  if (prime < 3 || cln::mod(prime, 4) != 3 || !probable_prime(prime)) {
    throw std::invalid_argument("modular field: the modulus must be a prime = 3 (mod 4)");
  }
  ring_ = cln::find_modint_ring(prime_);
}

std::size_t Field::bits() const { return cln::integer_length(prime_); }

std::optional<cln::cl_MI> Field::from_rational(const cln::cl_RA& q) const {
  const cln::cl_MI denominator = from_integer(cln::denominator(q));
  if (cln::zerop(denominator)) return std::nullopt;
  return from_integer(cln::numerator(q)) * cln::recip(denominator);
}

std::optional<cln::cl_MI> Field::inverse(const cln::cl_MI& a) const {
  // CLN's recip(0) throws from a conversion; test first instead.
  if (cln::zerop(a)) return std::nullopt;
  return cln::recip(a);
}

std::optional<cln::cl_MI> Field::power(const cln::cl_MI& a, const cln::cl_I& n) const {
  if (cln::zerop(n)) return one();
  if (n > 0) return cln::expt_pos(a, n);
  const std::optional<cln::cl_MI> reciprocal = inverse(a);
  if (!reciprocal) return std::nullopt;
  return cln::expt_pos(*reciprocal, -n);
}

std::optional<cln::cl_MI> Field::square_root(const cln::cl_MI& a) const {
  // For p = 3 (mod 4), a^((p+1)/4) squares to a exactly when a is a square.
  const cln::cl_MI root =
      cln::zerop(a) ? a : cln::expt_pos(a, cln::exquopos(prime_ + 1, cln::cl_I(4)));
  if (root * root != a) return std::nullopt;
  return root;
}

cln::cl_MI Field::random_element(DeterministicRng& rng) const {
  return from_integer(rng.random_below(prime_));
}

// ---------------------------------------------------------------------------
// Gaussian numbers

Gaussian multiply(const Gaussian& a, const Gaussian& b) {
  return Gaussian{a.re * b.re - a.im * b.im, a.re * b.im + a.im * b.re};
}

Gaussian square(const Gaussian& a) {
  const cln::cl_MI cross = a.re * a.im;
  return Gaussian{(a.re + a.im) * (a.re - a.im), cross + cross};
}

Gaussian conjugate(const Gaussian& a) { return Gaussian{a.re, -a.im}; }

std::optional<Gaussian> inverse(const Field& field, const Gaussian& a) {
  // re^2 + im^2 = 0 forces re = im = 0 because -1 is not a square mod p.
  const std::optional<cln::cl_MI> reciprocal_norm = field.inverse(a.re * a.re + a.im * a.im);
  if (!reciprocal_norm) return std::nullopt;
  return Gaussian{a.re * *reciprocal_norm, -(a.im * *reciprocal_norm)};
}

std::optional<Gaussian> power(const Field& field, const Gaussian& a, const cln::cl_I& n) {
  Gaussian base = a;
  cln::cl_I exponent = n;
  if (cln::minusp(n)) {
    const std::optional<Gaussian> reciprocal = inverse(field, a);
    if (!reciprocal) return std::nullopt;
    base = *reciprocal;
    exponent = -n;
  }
  if (cln::zerop(exponent)) return Gaussian{field.one(), field.zero()};
  // Left to right over the bits of the exponent, starting below the top bit.
  Gaussian result = base;
  for (std::size_t bit = cln::integer_length(exponent) - 1; bit-- > 0;) {
    result = square(result);
    if (cln::logbitp(bit, exponent)) result = multiply(result, base);
  }
  return result;
}

UnitPoint unit_point_from_t(const Field& field, const cln::cl_MI& t) {
  const cln::cl_MI t_squared = t * t;
  const std::optional<cln::cl_MI> reciprocal = field.inverse(field.one() + t_squared);
  if (!reciprocal) throw std::logic_error("1 + t^2 = 0 mod p although p = 3 (mod 4)");
  return UnitPoint{(field.one() - t_squared) * *reciprocal, (t + t) * *reciprocal};
}

std::vector<UnitPoint> unit_points_from_t(const Field& field, std::span<const cln::cl_MI> ts) {
  // prefix[k] = d_0 * ... * d_{k-1} for the denominators d = 1 + t^2.
  std::vector<cln::cl_MI> squares;
  std::vector<cln::cl_MI> prefix;
  squares.reserve(ts.size());
  prefix.reserve(ts.size() + 1);
  prefix.push_back(field.one());
  for (const cln::cl_MI& t : ts) {
    squares.push_back(t * t);
    prefix.push_back(prefix.back() * (field.one() + squares.back()));
  }
  std::optional<cln::cl_MI> suffix_inverse = field.inverse(prefix.back());
  if (!suffix_inverse) throw std::logic_error("1 + t^2 = 0 mod p although p = 3 (mod 4)");
  // Walking back, suffix_inverse = 1/(d_0 * ... * d_k), so 1/d_k =
  // suffix_inverse * prefix[k], and then drop d_k from suffix_inverse.
  std::vector<UnitPoint> points(ts.size());
  for (std::size_t k = ts.size(); k-- > 0;) {
    const cln::cl_MI reciprocal = *suffix_inverse * prefix[k];
    const cln::cl_MI denominator = field.one() + squares[k];
    *suffix_inverse = *suffix_inverse * denominator;
    points[k] = UnitPoint{(field.one() - squares[k]) * reciprocal, (ts[k] + ts[k]) * reciprocal};
  }
  return points;
}

// ---------------------------------------------------------------------------
// Factoring radicands

std::optional<std::vector<PrimePower>> factor_by_trial_division(const cln::cl_I& n) {
  if (n < 1) throw std::invalid_argument("factor_by_trial_division: n must be positive");
  std::vector<PrimePower> factors;
  cln::cl_I rest = n;
  bool rest_is_prime = false;  // proven when the next trial divisor exceeds sqrt(rest)
  for (const std::uint32_t p : small_primes()) {
    const cln::cl_I divisor(static_cast<unsigned long>(p));
    if (divisor * divisor > rest) {
      rest_is_prime = true;
      break;
    }
    std::uint64_t exponent = 0;
    for (;;) {
      const cln::cl_I_div_t division = cln::floor2(rest, divisor);
      if (!cln::zerop(division.remainder)) break;
      rest = division.quotient;
      ++exponent;
    }
    if (exponent > 0) factors.push_back(PrimePower{divisor, exponent});
  }
  if (rest == 1) return factors;
  // No prime factor below 2^16: below 2^32 that makes `rest` a prime.
  const cln::cl_I limit_squared = cln::cl_I(static_cast<unsigned long>(trial_division_limit)) *
                                  cln::cl_I(static_cast<unsigned long>(trial_division_limit));
  if (rest_is_prime || rest < limit_squared) {
    factors.push_back(PrimePower{rest, 1});
    return factors;
  }
  // A large cofactor is taken as prime only when it is a probable prime and
  // not a perfect square; choose_prime and SquareRoots verify the roots.
  cln::cl_I root;
  if (!cln::sqrtp(rest, &root) && cln::isprobprime(rest)) {
    factors.push_back(PrimePower{rest, 1});
    return factors;
  }
  return std::nullopt;
}

// ---------------------------------------------------------------------------
// Prime selection

std::optional<cln::cl_I> choose_prime(DeterministicRng& rng,
                                      std::span<const cln::cl_I> must_be_squares,
                                      std::size_t min_bits) {
  std::vector<cln::cl_I> primes(must_be_squares.begin(), must_be_squares.end());
  std::sort(primes.begin(), primes.end(),
            [](const cln::cl_I& a, const cln::cl_I& b) { return a < b; });
  primes.erase(std::unique(primes.begin(), primes.end()), primes.end());

  // p = 3 (mod 4); if 2 must be a square, p = 7 (mod 8).
  const bool needs_two = std::find(primes.begin(), primes.end(), cln::cl_I(2)) != primes.end();
  cln::cl_I modulus = needs_two ? 8 : 4;
  cln::cl_I residue = needs_two ? 7 : 3;
  for (const cln::cl_I& q : primes) {
    if (q <= 2) continue;  // 1 is a square; 2 is handled above
    // Quadratic reciprocity with p = 3 (mod 4): (q/p) = (p/q) when q = 1
    // (mod 4) and -(p/q) when q = 3 (mod 4). So pick p mod q accordingly.
    const int wanted = cln::mod(q, 4) == 1 ? 1 : -1;
    // Half the residues qualify when q is prime; the bound only stops a
    // caller who passed a square.
    cln::cl_I residue_mod_q;
    int draws = 0;
    do {
      if (++draws > 1000) return std::nullopt;
      residue_mod_q = 1 + rng.random_below(q - 1);
    } while (cln::jacobi(residue_mod_q, q) != wanted);
    // Chinese remainder: keep `residue` mod `modulus`, add residue_mod_q mod q.
    const cln::cl_modint_ring ring_q = cln::find_modint_ring(q);
    const cln::cl_MI step = (ring_q->canonhom(residue_mod_q) - ring_q->canonhom(residue)) *
                            cln::recip(ring_q->canonhom(modulus));
    residue = residue + modulus * ring_q->retract(step);
    modulus = modulus * q;
    if (cln::integer_length(modulus) > 1024) return std::nullopt;
  }

  // Search the progression residue + k*modulus upward from a random start of
  // the wanted size (at least 64 bits more than the modulus).
  const std::size_t bits = std::max<std::size_t>(min_bits, cln::integer_length(modulus) + 64);
  const cln::cl_I start =
      cln::ash(cln::cl_I(1), static_cast<sintC>(bits - 1)) + rng.random_bits(bits - 1);
  cln::cl_I candidate = start + cln::mod(residue - start, modulus);
  for (int attempt = 0; attempt < 100000; ++attempt, candidate = candidate + modulus) {
    if (!probable_prime(candidate)) continue;
    const bool all_squares = std::all_of(primes.begin(), primes.end(), [&](const cln::cl_I& q) {
      return q == 1 || cln::jacobi(q, candidate) == 1;
    });
    if (cln::mod(candidate, 4) == 3 && all_squares) return candidate;
  }
  return std::nullopt;
}

// ---------------------------------------------------------------------------
// Square roots

std::optional<SquareRoots> SquareRoots::create(const Field& field,
                                               std::span<const cln::cl_I> primes) {
  SquareRoots roots;
  for (const cln::cl_I& q : primes) {
    const cln::cl_MI image = field.from_integer(q);
    if (cln::zerop(image)) return std::nullopt;
    const std::optional<cln::cl_MI> root = field.square_root(image);
    if (!root) return std::nullopt;
    roots.roots_.emplace(q, *root);
  }
  return roots;
}

const cln::cl_MI& SquareRoots::root_of_prime(const cln::cl_I& q) const {
  const auto found = roots_.find(q);
  if (found == roots_.end()) throw std::out_of_range("SquareRoots: no root chosen for a prime");
  return found->second;
}

cln::cl_MI SquareRoots::root_of_factored(const Field& field,
                                         std::span<const PrimePower> factors) const {
  cln::cl_MI result = field.one();
  for (const PrimePower& factor : factors) {
    // prime^(e/2) taken out of the root: sqrt(q^e) = q^floor(e/2) * sqrt(q)^(e mod 2).
    const cln::cl_I whole_exponent(static_cast<unsigned long>(factor.exponent / 2));
    if (cln::plusp(whole_exponent)) {
      result = result * cln::expt_pos(field.from_integer(factor.prime), whole_exponent);
    }
    if (factor.exponent % 2 == 1) result = result * root_of_prime(factor.prime);
  }
  return result;
}

}  // namespace dc::trig::modular
