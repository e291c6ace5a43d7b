#include "trig/modular_program.hpp"

namespace dc::trig::detail {

// e^{i angle} = prod (e^{i symbol/m})^(coefficient*m) * (e^{i pi/12})^twelfths.
std::optional<mod::Gaussian> Evaluator::exp_i(const Angle& angle, const PointValues& point) const {
  // Starts empty rather than at 1 to save a multiplication per angle.
  std::optional<mod::Gaussian> result;
  // (e^{i pi/12})^24 = 1, so the offset only matters mod 24.
  const cln::cl_I twelfths = cln::mod(angle.twelfths_of_pi, 24);
  if (!cln::zerop(twelfths)) result = mod::power(field_, *pi_over_12_, twelfths);
  for (const auto& [symbol, coefficient] : angle.terms) {
    const cln::cl_I& multiplier = program_.symbols[symbol].angle_multiplier;
    const cln::cl_I exponent =
        cln::numerator(coefficient) * cln::exquo(multiplier, cln::denominator(coefficient));
    const std::optional<mod::Gaussian> factor = mod::power(field_, *point.base[symbol], exponent);
    if (!factor) return std::nullopt;
    result = result ? mod::multiply(*result, *factor) : *factor;
  }
  if (!result) return mod::Gaussian{field_.one(), field_.zero()};  // the angle 0
  return result;
}

std::optional<std::vector<cln::cl_MI>> Evaluator::run(const PointValues& point,
                                                      std::uint32_t signs) const {
  std::vector<cln::cl_MI> value(program_.nodes.size());
  std::vector<std::optional<mod::Gaussian>> angle_value(program_.angles.size());
  for (std::size_t n = 0; n < program_.nodes.size(); ++n) {
    const Node& node = program_.nodes[n];
    switch (node.op) {
      case Op::rational:
        if (!rational_images_[node.index]) return std::nullopt;
        value[n] = *rational_images_[node.index];
        break;
      case Op::radical:
        if (!radical_images_[node.index]) return std::nullopt;
        value[n] = *radical_images_[node.index];
        break;
      case Op::root: {
        // The root a^((p+1)/4), a function of a's value alone, so equal
        // radicands get equal roots; the sign is the caller's choice.
        const std::optional<cln::cl_MI> root = field_.square_root(value[node.index]);
        if (!root) return std::nullopt;
        value[n] = (signs >> node.count) & 1u ? -*root : *root;
        break;
      }
      case Op::symbol:
        value[n] = point.bare[node.index];
        break;
      case Op::pi:
        value[n] = point.pi;
        break;
      case Op::add: {
        cln::cl_MI sum = field_.zero();
        for (std::size_t i = 0; i < node.count; ++i) {
          sum = sum + value[program_.operands[node.index + i]];
        }
        value[n] = sum;
        break;
      }
      case Op::mul: {
        cln::cl_MI product = field_.one();
        for (std::size_t i = 0; i < node.count; ++i) {
          product = product * value[program_.operands[node.index + i]];
        }
        value[n] = product;
        break;
      }
      case Op::negate:
        value[n] = -value[node.index];
        break;
      case Op::power: {
        const std::optional<cln::cl_MI> result =
            field_.power(value[node.index], program_.exponents[node.count]);
        if (!result) return std::nullopt;
        value[n] = *result;
        break;
      }
      case Op::sin:
      case Op::cos:
      case Op::tan: {
        std::optional<mod::Gaussian>& e = angle_value[node.index];
        if (!e) {
          e = exp_i(program_.angles[node.index], point);
          if (!e) return std::nullopt;
        }
        if (node.op == Op::cos) {
          value[n] = e->re;
        } else if (node.op == Op::sin) {
          value[n] = e->im;
        } else {
          const std::optional<cln::cl_MI> secant = field_.inverse(e->re);
          if (!secant) return std::nullopt;
          value[n] = e->im * *secant;
        }
        break;
      }
    }
  }
  return value;
}

}  // namespace dc::trig::detail
