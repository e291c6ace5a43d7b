#pragma once
#ifndef DC_TRIG_INTERNAL
#error "a trig-internal header: only src/trig includes it (src/trig/CMakeLists.txt)"
#endif
// Internal to the trig layer: the two conversions of GiNaC values that its
// files share, an exact rational from a GiNaC number known to be rational
// and the text of an expression for a reason or an error.

#include <string>

#include <cln/rational.h>
#include <ginac/ginac.h>

#include "expr/printer.hpp"

namespace dc::trig::detail {

inline std::string show(const GiNaC::ex& e) { return expr::describe(e); }

inline cln::cl_RA rational_of(const GiNaC::numeric& n) { return cln::the<cln::cl_RA>(n.to_cl_N()); }

}  // namespace dc::trig::detail
