#include "expr/syntax.hpp"

#include <stdexcept>
#include <unordered_map>

namespace dc::expr {
namespace {

using GiNaC::ex;
using Kind = SyntaxNode::Kind;

cln::cl_RA rational_of(const GiNaC::numeric& n) { return cln::the<cln::cl_RA>(n.to_cl_N()); }

// Memoized by GiNaC object, so a shared subexpression (a product of many
// rotations is a DAG) becomes one shared subtree; `alive_` keeps every key's
// object alive. Which subexpressions GiNaC shares differs from run to run, so
// the modular check charges no work for such trees (their position is 0).
class Reader {
 public:
  SyntaxTree read(const ex& e) {
    const GiNaC::basic* key = &GiNaC::ex_to<GiNaC::basic>(e);
    if (auto found = memo_.find(key); found != memo_.end()) return found->second;
    alive_.push_back(e);
    SyntaxTree s = build(e);
    memo_.emplace(key, s);
    return s;
  }

 private:
  SyntaxTree build(const ex& e) {
    const SourcePosition none{0, 0};
    if (GiNaC::is_a<GiNaC::numeric>(e)) {
      const auto& n = GiNaC::ex_to<GiNaC::numeric>(e);
      if (!n.is_real())
        throw std::invalid_argument("complex number; the identity is over the reals");
      if (!n.is_rational()) {
        throw std::invalid_argument(
            "floating-point number, not exact rational (only exact rationals are supported)");
      }
      return make_number(rational_of(n), none, e);
    }
    if (GiNaC::is_a<GiNaC::symbol>(e)) {
      auto node = std::make_shared<SyntaxNode>();
      node->kind = Kind::symbol;
      node->position = none;
      node->symbol = e;
      node->value = e;
      return node;
    }
    if (GiNaC::is_a<GiNaC::constant>(e)) {
      if (!e.is_equal(GiNaC::Pi)) throw std::invalid_argument("constant other than Pi");
      return make_node(Kind::pi, {}, none, e);
    }
    if (GiNaC::is_a<GiNaC::add>(e) || GiNaC::is_a<GiNaC::mul>(e)) {
      std::vector<SyntaxTree> operands;
      operands.reserve(e.nops());
      for (std::size_t i = 0; i < e.nops(); ++i) operands.push_back(read(e.op(i)));
      return make_node(GiNaC::is_a<GiNaC::add>(e) ? Kind::sum : Kind::product, std::move(operands),
                       none, e);
    }
    if (GiNaC::is_a<GiNaC::power>(e)) {
      return make_node(Kind::power, {read(e.op(0)), read(e.op(1))}, none, e);
    }
    if (GiNaC::is_a<GiNaC::function>(e)) {
      Kind kind;
      if (is_ex_the_function(e, GiNaC::sin)) {
        kind = Kind::sin;
      } else if (is_ex_the_function(e, GiNaC::cos)) {
        kind = Kind::cos;
      } else if (is_ex_the_function(e, GiNaC::tan)) {
        kind = Kind::tan;
      } else {
        throw std::invalid_argument("function other than sin, cos, tan");
      }
      return make_node(kind, {read(e.op(0))}, none, e);
    }
    throw std::invalid_argument("not a number, symbol, sum, product, power or trig function");
  }

  std::unordered_map<const GiNaC::basic*, SyntaxTree> memo_;
  std::vector<ex> alive_;
};

}  // namespace

SyntaxTree make_number(const cln::cl_RA& number, SourcePosition at, GiNaC::ex value) {
  auto node = std::make_shared<SyntaxNode>();
  node->kind = Kind::number;
  node->position = at;
  node->number = number;
  node->value = std::move(value);
  return node;
}

SyntaxTree make_node(SyntaxNode::Kind kind, std::vector<SyntaxTree> operands, SourcePosition at,
                     GiNaC::ex value) {
  auto node = std::make_shared<SyntaxNode>();
  node->kind = kind;
  node->position = at;
  node->operands = std::move(operands);
  node->value = std::move(value);
  return node;
}

SyntaxTree syntax_of(const GiNaC::ex& e) { return Reader().read(e); }

Parsed parsed_of(const GiNaC::ex& e) { return Parsed{e, syntax_of(e)}; }

}  // namespace dc::expr

namespace dc::expr {

std::optional<cln::cl_RA> rational_constant(const SyntaxNode& e) {
  switch (e.kind) {
    case SyntaxNode::Kind::number:
      return e.number;
    case SyntaxNode::Kind::negate: {
      auto v = rational_constant(*e.operands.front());
      if (!v) return std::nullopt;
      return -*v;
    }
    case SyntaxNode::Kind::reciprocal: {
      auto v = rational_constant(*e.operands.front());
      if (!v || cln::zerop(*v)) return std::nullopt;
      return cln::recip(*v);
    }
    case SyntaxNode::Kind::sum:
    case SyntaxNode::Kind::product: {
      const bool sum = e.kind == SyntaxNode::Kind::sum;
      cln::cl_RA total = sum ? 0 : 1;
      for (const auto& o : e.operands) {
        auto v = rational_constant(*o);
        if (!v) return std::nullopt;
        total = sum ? total + *v : total * *v;
      }
      return total;
    }
    case SyntaxNode::Kind::power: {
      auto base = rational_constant(*e.operands[0]);
      auto k = rational_constant(*e.operands[1]);
      // The parser bounds exponents and the digits they make.
      if (!base || !k || cln::denominator(*k) != 1) return std::nullopt;
      const cln::cl_I n = cln::the<cln::cl_I>(*k);
      if (cln::zerop(*base) && !cln::plusp(n)) return std::nullopt;
      if (cln::integer_length(n) > 32) return std::nullopt;
      return cln::expt(*base, static_cast<sintL>(cln::cl_I_to_long(n)));
    }
    case SyntaxNode::Kind::symbol:
    case SyntaxNode::Kind::pi:
    case SyntaxNode::Kind::sin:
    case SyntaxNode::Kind::cos:
    case SyntaxNode::Kind::tan:
    case SyntaxNode::Kind::sqrt:
      return std::nullopt;
    default:
      return std::nullopt;
  }
}

}  // namespace dc::expr
