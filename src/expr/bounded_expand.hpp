#pragma once
// GiNaC's expand() with a limit. GiNaC expands eagerly and without one:
// (sin(x) + cos(x) + sin(y) + cos(y) + sin(z))^3000, a legal 60-byte
// expression, would need about 3 * 10^12 terms, and GiNaC first tries to
// reserve room for them (std::bad_alloc) or runs for hours. Every expand of
// an expression that comes from the user goes through here.

#include <cstddef>
#include <optional>

#include <ginac/ginac.h>

namespace dc::expr {

/// Most terms an expansion may produce; real derivations stay under 100.
inline constexpr double max_expanded_terms = 20'000;

/// An upper bound on the number of terms of e.expand() and of every
/// subexpression GiNaC expands on the way (functions' arguments are not
/// expanded by GiNaC, so they count as one term). Linear in the DAG size;
/// saturates instead of overflowing.
[[nodiscard]] double expanded_terms_bound(const GiNaC::ex& e);

/// e.expand(), or nullopt when expanded_terms_bound(e) > max_terms.
[[nodiscard]] std::optional<GiNaC::ex> bounded_expand(const GiNaC::ex& e,
                                                      double max_terms = max_expanded_terms);

/// e.expand() when that is within the bound, else e as it is: for messages
/// and suggestions, which may show an expression unexpanded.
[[nodiscard]] GiNaC::ex expand_or_keep(const GiNaC::ex& e, double max_terms = max_expanded_terms);

}  // namespace dc::expr
