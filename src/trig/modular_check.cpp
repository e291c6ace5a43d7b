#include "trig/modular_check.hpp"

#include <algorithm>
#include <cstdint>
#include <map>
#include <numeric>
#include <optional>
#include <ostream>
#include <random>
#include <sstream>
#include <stdexcept>
#include <streambuf>
#include <unordered_map>
#include <utility>
#include <vector>

#include <cln/integer_io.h>
#include <cln/rational.h>

#include "expr/syntax.hpp"
#include "trig/modular_field.hpp"

// How this works. The two sides are first compiled, once, into a
// straight-line program over their distinct GiNaC nodes (memoized by the
// address of the underlying GiNaC::basic, so shared subexpressions of a DAG
// are compiled once), with an explicit stack instead of recursion, so neither
// deep nor heavily shared trees are a problem. The compiler also rejects
// everything outside the fragment, collects the radicands whose square roots
// need images, and the denominators that fix each symbol's base angle. Then
// a prime is chosen and the program is run at random points.
//
// The only recursion is in reading an angle (the argument of sin, cos, tan),
// bounded by max_angle_depth; GiNaC flattens sums and distributes numeric
// factors, so real rational-linear angles are two or three levels deep.

namespace dc::trig {
namespace {

namespace mod = modular;
using expr::SyntaxNode;
using GiNaC::ex;
using Kind = SyntaxNode::Kind;

constexpr int max_angle_depth = 32;
constexpr std::size_t max_radicand_bits = 4096;
constexpr std::size_t max_description_chars = 200;
constexpr std::size_t prime_min_bits = 127;

// Internal signal: the input is outside what this evaluator handles.
struct NotEvaluable {
  std::string reason;
};

// A stream buffer that stops the print after `limit` characters by throwing:
// printing a DAG as a tree can take exponential time, so a cap on the output
// alone is not enough, the printing itself must be cut short.
class BoundedBuffer : public std::streambuf {
 public:
  struct Full {};
  explicit BoundedBuffer(std::size_t limit) : limit_(limit) {}
  [[nodiscard]] const std::string& text() const { return text_; }

 protected:
  int_type overflow(int_type ch) override {
    if (traits_type::eq_int_type(ch, traits_type::eof())) return traits_type::not_eof(ch);
    if (text_.size() >= limit_) throw Full{};
    text_.push_back(traits_type::to_char_type(ch));
    return ch;
  }
  std::streamsize xsputn(const char* s, std::streamsize count) override {
    for (std::streamsize i = 0; i < count; ++i) overflow(traits_type::to_int_type(s[i]));
    return count;
  }

 private:
  std::size_t limit_;
  std::string text_;
};

// GiNaC's own rendering of e, cut to max_description_chars.
std::string describe(const ex& e) {
  BoundedBuffer buffer(max_description_chars);
  std::ostream out(&buffer);
  // With badbit in the mask, the stream rethrows what the buffer throws.
  out.exceptions(std::ios::badbit);
  try {
    out << e;
  } catch (const BoundedBuffer::Full&) {
    return buffer.text() + "...";
  }
  return buffer.text();
}

[[noreturn]] void reject(const expr::SyntaxNode& where, const std::string& why) {
  throw NotEvaluable{describe(where.value) + ": " + why};
}

// ---------------------------------------------------------------------------
// The compiled program

enum class Op { rational, radical, symbol, pi, add, mul, negate, power, sin, cos, tan };

// Plain indices only, so that the node vector grows cheaply: operands and
// exponents live in tables of the program.
struct Node {
  Op op = Op::rational;
  /// rational, radical, symbol: index into its table; power: the base
  /// node; sin, cos, tan: the angle; add, mul: the first operand in
  /// Compiler::operands.
  std::size_t index = 0;
  /// add, mul: the number of operands; power: index into exponents.
  std::size_t count = 0;
};

/// b^(k/2) for a positive rational b and an odd integer k.
struct Radical {
  std::vector<mod::PrimePower> factors;  ///< of numerator(b) * denominator(b)
  cln::cl_I denominator;                 ///< of b: sqrt(a/c) = sqrt(a*c)/c
  cln::cl_I exponent;                    ///< k
};

/// sum of coefficient * symbol + twelfths * pi/12.
struct Angle {
  std::vector<std::pair<std::size_t, cln::cl_RA>> terms;
  cln::cl_I twelfths_of_pi;
};

struct SymbolInfo {
  std::string name;
  bool in_angle = false;
  /// m: lcm of the denominators of this symbol's coefficients in all
  /// angles; the base angle is symbol/m.
  cln::cl_I angle_multiplier = 1;
};

/// A rational-linear form while reading an angle.
struct LinearForm {
  std::map<std::size_t, cln::cl_RA> coefficients;  // symbol index -> coefficient
  cln::cl_RA pi = 0;
  cln::cl_RA constant = 0;

  [[nodiscard]] bool is_constant() const { return coefficients.empty() && cln::zerop(pi); }
  void add(const LinearForm& other) {
    for (const auto& [symbol, coefficient] : other.coefficients) {
      const cln::cl_RA sum = coefficients[symbol] + coefficient;
      if (cln::zerop(sum)) {
        coefficients.erase(symbol);
      } else {
        coefficients[symbol] = sum;
      }
    }
    pi = pi + other.pi;
    constant = constant + other.constant;
  }
  void scale(const cln::cl_RA& factor) {
    if (cln::zerop(factor)) coefficients.clear();
    for (auto& entry : coefficients) entry.second = entry.second * factor;
    pi = pi * factor;
    constant = constant * factor;
  }
};

class Compiler {
 public:
  explicit Compiler(Budget* budget) : budget_(budget) {}
  /// Compiles `root` (sharing nodes with earlier calls) and returns its node.
  std::size_t compile(const expr::SyntaxTree& root);

  std::vector<Node> nodes;  // in an order where operands come first
  std::vector<std::size_t> operands;
  std::vector<cln::cl_I> exponents;
  std::vector<cln::cl_RA> rationals;
  std::vector<Radical> radicals;
  std::vector<Angle> angles;
  std::vector<SymbolInfo> symbols;
  std::size_t written_nodes = 0;  ///< nodes read from a parsed text

 private:
  std::size_t add_node(const SyntaxNode* key, Node node);
  Node leaf(const SyntaxNode& e);
  Node radical(const SyntaxNode& whole, const cln::cl_RA& radicand, const cln::cl_I& k);
  std::size_t symbol_index(const GiNaC::ex& symbol);
  std::size_t angle_index(const SyntaxNode& function);
  LinearForm linear(const SyntaxNode& e, int depth, const SyntaxNode& whole);

  Budget* budget_;
  std::unordered_map<const SyntaxNode*, std::size_t> node_of_;
  std::map<std::string, std::size_t> symbol_of_;
};

std::size_t Compiler::compile(const expr::SyntaxTree& root) {
  struct Frame {
    const SyntaxNode* node;
    bool expanded = false;
  };
  std::vector<Frame> stack{{root.get(), false}};
  while (!stack.empty()) {
    Frame& top = stack.back();
    const SyntaxNode* const key = top.node;
    if (node_of_.contains(key)) {
      stack.pop_back();
      continue;
    }
    // Only written nodes are charged: a tree read off GiNaC's form (built by
    // the kernel, position 0) has a shape that changes from run to run, and
    // the work charged must not.
    if (budget_ != nullptr && key->position.line != 0) {
      budget_->charge(1, "the modular check's compilation");
      ++written_nodes;
    }
    // What this node needs compiled first.
    std::vector<const SyntaxNode*> children;
    const SyntaxNode& e = *key;
    switch (e.kind) {
      case Kind::sum:
      case Kind::product:
        for (const auto& o : e.operands) children.push_back(o.get());
        break;
      case Kind::negate:
      case Kind::reciprocal:
        children.push_back(e.operands.front().get());
        break;
      case Kind::power: {
        const SyntaxNode& base = *e.operands[0];
        const std::optional<cln::cl_RA> k = expr::rational_constant(*e.operands[1]);
        if (!k) reject(e, "symbolic exponent");
        if (cln::denominator(*k) == 1) {
          // sqrt(b)^(2n) is b^n where b >= 0, the side's domain.
          const bool even_power_of_root =
              base.kind == Kind::sqrt && cln::evenp(cln::the<cln::cl_I>(*k));
          children.push_back(even_power_of_root ? base.operands.front().get() : &base);
        }
        break;
      }
      default:
        break;
    }
    if (children.empty() || top.expanded) {
      Node node;
      switch (e.kind) {
        case Kind::sum:
        case Kind::product:
          node.op = e.kind == Kind::sum ? Op::add : Op::mul;
          node.index = operands.size();
          node.count = children.size();
          for (const SyntaxNode* c : children) operands.push_back(node_of_.at(c));
          break;
        case Kind::negate:
          node.op = Op::negate;
          node.index = node_of_.at(children.front());
          break;
        case Kind::reciprocal:
          node.op = Op::power;
          node.index = node_of_.at(children.front());
          node.count = exponents.size();
          exponents.emplace_back(-1);
          break;
        case Kind::power:
          if (!children.empty()) {
            cln::cl_I k = cln::the<cln::cl_I>(*expr::rational_constant(*e.operands[1]));
            if (children.front() != e.operands[0].get()) k = cln::exquo(k, 2);
            node.op = Op::power;
            node.index = node_of_.at(children.front());
            node.count = exponents.size();
            exponents.push_back(k);
            break;
          }
          node = leaf(e);
          break;
        default:
          node = leaf(e);
          break;
      }
      stack.pop_back();
      add_node(key, std::move(node));
      continue;
    }
    top.expanded = true;
    for (auto c = children.rbegin(); c != children.rend(); ++c) stack.push_back({*c, false});
  }
  return node_of_.at(root.get());
}

std::size_t Compiler::add_node(const SyntaxNode* key, Node node) {
  nodes.push_back(std::move(node));
  node_of_.emplace(key, nodes.size() - 1);
  return nodes.size() - 1;
}

Node Compiler::leaf(const SyntaxNode& e) {
  Node node;
  switch (e.kind) {
    case Kind::number:
      node.op = Op::rational;
      node.index = rationals.size();
      rationals.push_back(e.number);
      return node;
    case Kind::symbol:
      node.op = Op::symbol;
      node.index = symbol_index(e.symbol);
      return node;
    case Kind::pi:
      node.op = Op::pi;
      return node;
    case Kind::sin:
    case Kind::cos:
    case Kind::tan:
      node.op = e.kind == Kind::sin ? Op::sin : e.kind == Kind::cos ? Op::cos : Op::tan;
      node.index = angle_index(e);
      return node;
    case Kind::sqrt: {
      const std::optional<cln::cl_RA> radicand = expr::rational_constant(*e.operands.front());
      if (!radicand) reject(e, "square root of a non-constant");
      return radical(e, *radicand, 1);
    }
    case Kind::power: {
      // A fractional exponent: only a constant's square root, b^(k/2).
      const cln::cl_RA k_halves = *expr::rational_constant(*e.operands[1]);
      if (cln::denominator(k_halves) != 2) {
        reject(e,
               "fractional exponent other than a half-integer (only square roots are supported)");
      }
      const std::optional<cln::cl_RA> base = expr::rational_constant(*e.operands[0]);
      if (!base) reject(e, "square root of a non-constant");
      return radical(e, *base, cln::numerator(k_halves));
    }
    default:
      reject(e, "not an expression the modular check evaluates");
  }
}

Node Compiler::radical(const SyntaxNode& whole, const cln::cl_RA& radicand, const cln::cl_I& k) {
  if (!cln::plusp(radicand)) reject(whole, "square root of a negative number");
  const cln::cl_I product = cln::numerator(radicand) * cln::denominator(radicand);
  if (cln::integer_length(product) > max_radicand_bits) reject(whole, "radicand too large");
  std::optional<std::vector<mod::PrimePower>> factors = mod::factor_by_trial_division(product);
  if (!factors) reject(whole, "radicand has a large factor that trial division cannot split");
  Node node;
  node.op = Op::radical;
  node.index = radicals.size();
  radicals.push_back(Radical{std::move(*factors), cln::denominator(radicand), k});
  return node;
}

std::size_t Compiler::symbol_index(const GiNaC::ex& symbol) {
  const std::string name = GiNaC::ex_to<GiNaC::symbol>(symbol).get_name();
  const auto [entry, inserted] = symbol_of_.emplace(name, symbols.size());
  if (inserted) symbols.push_back(SymbolInfo{name});
  return entry->second;
}

std::size_t Compiler::angle_index(const SyntaxNode& function) {
  const SyntaxNode& argument = *function.operands.front();
  const LinearForm form = linear(argument, 0, function);
  if (!cln::zerop(form.constant)) {
    reject(function, "the angle has a constant term " + describe(GiNaC::numeric(form.constant)) +
                         " in radians, not a rational multiple of Pi");
  }
  const cln::cl_RA twelfths = form.pi * 12;
  if (cln::denominator(twelfths) != 1) {
    reject(function, "constant angle " + describe(GiNaC::numeric(form.pi) * GiNaC::Pi) +
                         " is not a multiple of pi/12");
  }
  Angle angle;
  angle.twelfths_of_pi = cln::numerator(twelfths);
  for (const auto& [symbol, coefficient] : form.coefficients) {
    angle.terms.emplace_back(symbol, coefficient);
    SymbolInfo& info = symbols[symbol];
    info.in_angle = true;
    info.angle_multiplier = cln::lcm(info.angle_multiplier, cln::denominator(coefficient));
  }
  angles.push_back(std::move(angle));
  return angles.size() - 1;
}

LinearForm Compiler::linear(const SyntaxNode& e, int depth, const SyntaxNode& whole) {
  if (depth > max_angle_depth) reject(whole, "angle nested too deeply");
  if (budget_ != nullptr && e.position.line != 0)
    budget_->charge(1, "the modular check's compilation");
  LinearForm form;
  switch (e.kind) {
    case Kind::number:
      form.constant = e.number;
      return form;
    case Kind::symbol:
      form.coefficients.emplace(symbol_index(e.symbol), cln::cl_RA(1));
      return form;
    case Kind::pi:
      form.pi = 1;
      return form;
    case Kind::sum:
      for (const auto& o : e.operands) form.add(linear(*o, depth + 1, whole));
      return form;
    case Kind::negate:
      form = linear(*e.operands.front(), depth + 1, whole);
      form.scale(-1);
      return form;
    case Kind::product:
    case Kind::reciprocal:
    case Kind::power:
      break;
    default:
      reject(whole, "angle is not a rational-linear combination of symbols and Pi");
  }
  if (const std::optional<cln::cl_RA> c = expr::rational_constant(e)) {
    form.constant = *c;
    return form;
  }
  if (e.kind != Kind::product) reject(whole, "angle is not rational-linear in the symbols");
  form.constant = 1;
  for (const auto& o : e.operands) {
    LinearForm factor = linear(*o, depth + 1, whole);
    if (factor.is_constant()) {
      form.scale(factor.constant);
    } else if (form.is_constant()) {
      factor.scale(form.constant);
      form = std::move(factor);
    } else {
      reject(whole, "angle is not rational-linear in the symbols");
    }
  }
  return form;
}

// ---------------------------------------------------------------------------
// Evaluation at one point

struct PointValues {
  cln::cl_MI pi;
  std::vector<cln::cl_MI> bare;                    // per symbol
  std::vector<std::optional<mod::Gaussian>> base;  // per symbol in an angle: e^{i symbol/m}
};

class Evaluator {
 public:
  Evaluator(const Compiler& program, const mod::Field& field,
            std::vector<std::optional<cln::cl_MI>> rational_images,
            std::vector<std::optional<cln::cl_MI>> radical_images,
            std::optional<mod::Gaussian> pi_over_12)
      : program_(program),
        field_(field),
        rational_images_(std::move(rational_images)),
        radical_images_(std::move(radical_images)),
        pi_over_12_(std::move(pi_over_12)) {}

  /// The values of all nodes; nullopt when a denominator vanishes.
  std::optional<std::vector<cln::cl_MI>> run(const PointValues& point) const;

 private:
  std::optional<mod::Gaussian> exp_i(const Angle& angle, const PointValues& point) const;

  const Compiler& program_;
  const mod::Field& field_;
  std::vector<std::optional<cln::cl_MI>> rational_images_;
  std::vector<std::optional<cln::cl_MI>> radical_images_;
  std::optional<mod::Gaussian> pi_over_12_;  // e^{i pi/12}, when an angle needs it
};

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

std::optional<std::vector<cln::cl_MI>> Evaluator::run(const PointValues& point) const {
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

// One random seed per process: the input cannot know it, so one prime per
// run bounds a false identity's survival by (d/p)^k for every check alike
// (docs/architecture.md, "The second check").
std::uint64_t run_seed() {
  static const std::uint64_t seed = [] {
    std::random_device device;
    return (std::uint64_t{device()} << 32) ^ device();
  }();
  return seed;
}

// The run's prime, in which 2 and 3 have square roots (for multiples of
// 15 degrees), chosen once; an identity whose radicands have no square root
// modulo it draws a prime of its own.
std::optional<cln::cl_I> prime_for(const std::vector<cln::cl_I>& needed,
                                   mod::DeterministicRng& rng) {
  static const std::optional<cln::cl_I> shared = [] {
    mod::DeterministicRng own(run_seed() ^ 0x9e3779b97f4a7c15ULL);
    const std::vector<cln::cl_I> base{2, 3};
    return mod::choose_prime(own, base, prime_min_bits);
  }();
  if (shared) {
    const mod::Field field(*shared);
    if (mod::SquareRoots::create(field, needed)) return shared;
  }
  return mod::choose_prime(rng, needed, prime_min_bits);
}

ModularCheck not_evaluable(ModularCheck result, std::string reason) {
  result.outcome = ModularCheck::Outcome::not_evaluable;
  result.detail = std::move(reason);
  return result;
}

}  // namespace

ModularCheck modular_check(const expr::SyntaxTree& lhs, const expr::SyntaxTree& rhs,
                           std::uint64_t seed, int points, Budget* budget) {
  ModularCheck result;
  if (points < 1) return not_evaluable(result, "the number of points must be positive");

  Compiler program(budget);
  std::size_t lhs_node = 0;
  std::size_t rhs_node = 0;
  try {
    lhs_node = program.compile(lhs);
    rhs_node = program.compile(rhs);
  } catch (const NotEvaluable& error) {
    return not_evaluable(result, error.reason);
  }

  // Primes whose square roots need images.
  std::vector<cln::cl_I> needed;
  for (const Radical& radical : program.radicals) {
    for (const mod::PrimePower& factor : radical.factors) {
      if (factor.exponent % 2 == 1) needed.push_back(factor.prime);
    }
  }
  const bool needs_pi_over_12 = std::any_of(
      program.angles.begin(), program.angles.end(),
      [](const Angle& angle) { return !cln::zerop(cln::mod(angle.twelfths_of_pi, 24)); });
  if (needs_pi_over_12) {
    needed.push_back(2);
    needed.push_back(3);
  }
  std::sort(needed.begin(), needed.end(),
            [](const cln::cl_I& a, const cln::cl_I& b) { return a < b; });
  needed.erase(std::unique(needed.begin(), needed.end()), needed.end());

  mod::DeterministicRng rng(seed ^ run_seed());
  const std::optional<cln::cl_I> prime = prime_for(needed, rng);
  if (!prime) {
    return not_evaluable(result,
                         "no prime found for which all radicands have square roots (their "
                         "product is too large)");
  }
  const mod::Field field(*prime);
  result.prime_bits = field.bits();
  result.prime = *prime;
  const std::optional<mod::SquareRoots> roots = mod::SquareRoots::create(field, needed);
  if (!roots) return not_evaluable(result, "a radicand's prime factor has no square root mod p");

  // Point-independent images.
  std::vector<std::optional<cln::cl_MI>> rational_images;
  for (const cln::cl_RA& q : program.rationals) rational_images.push_back(field.from_rational(q));
  std::vector<std::optional<cln::cl_MI>> radical_images;
  for (const Radical& radical : program.radicals) {
    const std::optional<cln::cl_MI> reciprocal_denominator =
        field.inverse(field.from_integer(radical.denominator));
    if (!reciprocal_denominator) {
      radical_images.emplace_back();
      continue;
    }
    const cln::cl_MI root =
        roots->root_of_factored(field, radical.factors) * *reciprocal_denominator;
    radical_images.push_back(field.power(root, radical.exponent));
  }
  std::optional<mod::Gaussian> pi_over_12;
  if (needs_pi_over_12) {
    // cos(pi/12) = (sqrt6 + sqrt2)/4, sin(pi/12) = (sqrt6 - sqrt2)/4, with
    // sqrt6 = sqrt2*sqrt3 as in every other radical image.
    const cln::cl_MI root2 = roots->root_of_prime(2);
    const cln::cl_MI root6 = root2 * roots->root_of_prime(3);
    const cln::cl_MI quarter = *field.inverse(field.from_integer(4));
    pi_over_12 = mod::Gaussian{(root6 + root2) * quarter, (root6 - root2) * quarter};
  }
  const Evaluator evaluator(program, field, std::move(rational_images), std::move(radical_images),
                            pi_over_12);

  // Random values are drawn in the order of the symbols' names, not of
  // GiNaC's internal serial numbers, so the same input gives the same points
  // whatever else the process has created.
  std::vector<std::size_t> draw_order(program.symbols.size());
  std::iota(draw_order.begin(), draw_order.end(), std::size_t{0});
  std::stable_sort(draw_order.begin(), draw_order.end(), [&](std::size_t a, std::size_t b) {
    return program.symbols[a].name < program.symbols[b].name;
  });

  std::vector<std::size_t> angle_symbols;  // in draw order
  for (const std::size_t symbol : draw_order) {
    if (program.symbols[symbol].in_angle) angle_symbols.push_back(symbol);
  }
  std::vector<cln::cl_MI> ts;

  const std::int64_t max_attempts = 8 * std::int64_t{points} + 16;
  std::int64_t attempts = 0;
  PointValues point;
  point.bare.resize(program.symbols.size());
  point.base.resize(program.symbols.size());
  while (result.points < points && attempts < max_attempts) {
    ++attempts;
    if (budget != nullptr) budget->charge(program.written_nodes + 1, "the modular check");
    // Every symbol draws a value and a t, used or not, so that what one
    // symbol gets does not depend on how the others occur.
    point.pi = field.random_element(rng);
    ts.clear();
    for (const std::size_t symbol : draw_order) {
      point.bare[symbol] = field.random_element(rng);
      const cln::cl_MI t = field.random_element(rng);
      if (program.symbols[symbol].in_angle) ts.push_back(t);
    }
    const std::vector<mod::UnitPoint> unit_points = mod::unit_points_from_t(field, ts);
    for (std::size_t k = 0; k < angle_symbols.size(); ++k) {
      point.base[angle_symbols[k]] = mod::as_gaussian(unit_points[k]);
    }
    const std::optional<std::vector<cln::cl_MI>> values = evaluator.run(point);
    if (!values) continue;  // a denominator vanished here: try another point
    ++result.points;
    const cln::cl_MI difference = (*values)[lhs_node] - (*values)[rhs_node];
    if (!cln::zerop(difference)) {
      // The value and the prime differ from run to run: not in the message.
      result.outcome = ModularCheck::Outcome::nonzero;
      result.detail = "lhs - rhs is nonzero mod p at the " + std::to_string(result.points) +
                      (result.points == 1   ? "st"
                       : result.points == 2 ? "nd"
                       : result.points == 3 ? "rd"
                                            : "th") +
                      " random point";
      return result;
    }
  }
  if (result.points < points) {
    std::ostringstream detail;
    if (result.points == 0) {
      detail << "a denominator vanished at every sampled point (" << attempts << " tried)";
    } else {
      detail << "a denominator vanished at " << (attempts - result.points) << " of " << attempts
             << " sampled points; only " << result.points << " of " << points
             << " points evaluated";
    }
    return not_evaluable(result, detail.str());
  }
  result.outcome = ModularCheck::Outcome::zero_at_all_points;
  return result;
}

ModularCheck modular_check(const GiNaC::ex& lhs, const GiNaC::ex& rhs, std::uint64_t seed,
                           int points, Budget* budget) {
  ModularCheck result;
  expr::SyntaxTree left, right;
  try {
    left = expr::syntax_of(lhs);
    right = expr::syntax_of(rhs);
  } catch (const std::invalid_argument& e) {
    return not_evaluable(result, e.what());
  }
  return modular_check(left, right, seed, points, budget);
}

}  // namespace dc::trig
