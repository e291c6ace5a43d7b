#pragma once
#ifndef DC_TRIG_INTERNAL
#error "a trig-internal header: only src/trig includes it (src/trig/CMakeLists.txt)"
#endif
// Internal to the modular check (modular_check.cpp): the straight-line
// program both sides are compiled into (modular_compiler.cpp) and its
// evaluation in Z/pZ at one point (modular_evaluator.cpp). It shares no code
// with the normal form.

#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include <cln/integer.h>
#include <cln/modinteger.h>
#include <cln/rational.h>

#include "expr/syntax.hpp"
#include "trig/budget.hpp"
#include "trig/modular_field.hpp"

namespace dc::trig::detail {

namespace mod = modular;
using expr::SyntaxNode;
using Kind = SyntaxNode::Kind;

constexpr int max_angle_depth = 32;
constexpr std::size_t max_radicand_bits = 4096;
constexpr std::size_t max_description_chars = 200;

// Internal signal: the input is outside what this evaluator handles.
struct NotEvaluable {
  std::string reason;
};

/// GiNaC's rendering of the node, cut short, for a reason; throws NotEvaluable.
[[noreturn]] void reject(const expr::SyntaxNode& where, const std::string& why);

// ---------------------------------------------------------------------------
// The compiled program

enum class Op { rational, radical, root, symbol, pi, add, mul, negate, power, sin, cos, tan };

/// At most this many distinct radicands of square roots of non-constants:
/// every point is evaluated for each choice of their signs.
constexpr std::size_t max_root_classes = 6;

// Plain indices only, so that the node vector grows cheaply: operands and
// exponents live in tables of the program.
struct Node {
  Op op = Op::rational;
  /// rational, radical, symbol: index into its table; power, root: the base
  /// node; sin, cos, tan: the angle; add, mul: the first operand in
  /// Compiler::operands.
  std::size_t index = 0;
  /// add, mul: the number of operands; power: index into exponents; root:
  /// the radicand's class (equal radicands share one sign).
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
  /// The radicands of roots of non-constants, one per distinct GiNaC value.
  std::vector<GiNaC::ex> root_classes;
  std::size_t written_nodes = 0;  ///< nodes read from a parsed text

 private:
  Node root_of(const SyntaxNode& whole, const SyntaxNode& radicand);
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

  /// The values of all nodes, root class k taking the negated root when bit
  /// k of `signs` is set; nullopt when a denominator vanishes or a radicand
  /// has no square root mod p.
  std::optional<std::vector<cln::cl_MI>> run(const PointValues& point,
                                             std::uint32_t signs = 0) const;

 private:
  std::optional<mod::Gaussian> exp_i(const Angle& angle, const PointValues& point) const;

  const Compiler& program_;
  const mod::Field& field_;
  std::vector<std::optional<cln::cl_MI>> rational_images_;
  std::vector<std::optional<cln::cl_MI>> radical_images_;
  std::optional<mod::Gaussian> pi_over_12_;  // e^{i pi/12}, when an angle needs it
};

}  // namespace dc::trig::detail
