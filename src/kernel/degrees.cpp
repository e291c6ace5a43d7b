#include "kernel/degrees.hpp"

#include <sstream>

#include <cln/integer.h>
#include <cln/integer_io.h>
#include <cln/rational.h>
#include <cln/rational_io.h>

namespace dc::kernel {

std::string degrees_text(const cln::cl_RA& pi_multiple) {
  const cln::cl_RA d = pi_multiple * 180;
  std::ostringstream s;
  if (cln::denominator(d) == 1) {
    s << d;
    return s.str();
  }
  // A finite decimal when the denominator is 2^i 5^j.
  cln::cl_I den = cln::denominator(d);
  int places = 0;
  cln::cl_I rest = den;
  while (cln::zerop(cln::mod(rest, 2)) || cln::zerop(cln::mod(rest, 5))) {
    rest = cln::zerop(cln::mod(rest, 2)) ? cln::exquo(rest, 2) : cln::exquo(rest, 5);
  }
  if (rest == 1) {
    cln::cl_RA scaled = d;
    while (cln::denominator(scaled) != 1) {
      scaled = scaled * 10;
      ++places;
    }
    const cln::cl_I n = cln::numerator(scaled);
    std::ostringstream digits;
    digits << cln::abs(n);
    std::string text = digits.str();
    const auto p = static_cast<std::size_t>(places);
    if (text.size() <= p) text.insert(0, p + 1 - text.size(), '0');
    text.insert(text.size() - p, ".");
    return (cln::minusp(n) ? "-" : "") + text;
  }
  s << d;
  return s.str();
}

}  // namespace dc::kernel
