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
  // Iterative, with an explicit stack: GiNaC expressions can be nested ten
  // thousand levels deep. Each child's key is taken from the very handle
  // pushed, since op() of a sum may build a fresh object on every call.
  SyntaxTree read(const ex& root) {
    struct Frame {
      ex e;
      std::vector<ex> children;
      bool expanded = false;
    };
    const auto key_of = [](const ex& e) { return &GiNaC::ex_to<GiNaC::basic>(e); };
    std::vector<Frame> stack;
    stack.push_back(Frame{root, {}, false});
    while (!stack.empty()) {
      if (memo_.contains(key_of(stack.back().e))) {
        stack.pop_back();
        continue;
      }
      if (!stack.back().expanded) {
        stack.back().expanded = true;
        const ex e = stack.back().e;
        std::vector<ex> children;
        if (!GiNaC::is_a<GiNaC::numeric>(e) && !GiNaC::is_a<GiNaC::symbol>(e) &&
            !GiNaC::is_a<GiNaC::constant>(e)) {
          for (std::size_t i = 0; i < e.nops(); ++i) children.push_back(e.op(i));
        }
        stack.back().children = children;
        for (auto c = children.rbegin(); c != children.rend(); ++c) {
          stack.push_back(Frame{*c, {}, false});
        }
        continue;
      }
      Frame frame = std::move(stack.back());
      stack.pop_back();
      std::vector<SyntaxTree> operands;
      operands.reserve(frame.children.size());
      for (const ex& c : frame.children) operands.push_back(memo_.at(key_of(c)));
      for (ex& c : frame.children) alive_.push_back(std::move(c));
      const GiNaC::basic* key = key_of(frame.e);
      alive_.push_back(frame.e);
      memo_.emplace(key, build(frame.e, std::move(operands)));
    }
    return memo_.at(key_of(root));
  }

 private:
  static SyntaxTree build(const ex& e, std::vector<SyntaxTree> operands) {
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
      return make_node(GiNaC::is_a<GiNaC::add>(e) ? Kind::sum : Kind::product, std::move(operands),
                       none, e);
    }
    if (GiNaC::is_a<GiNaC::power>(e)) return make_node(Kind::power, std::move(operands), none, e);
    if (GiNaC::is_a<GiNaC::function>(e) && operands.size() == 1) {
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
      return make_node(kind, std::move(operands), none, e);
    }
    if (GiNaC::is_a<GiNaC::function>(e))
      throw std::invalid_argument("function other than sin, cos, tan");
    throw std::invalid_argument("not a number, symbol, sum, product, power or trig function");
  }

  std::unordered_map<const GiNaC::basic*, SyntaxTree> memo_;
  std::vector<ex> alive_;
};

}  // namespace

SyntaxNode::~SyntaxNode() {
  // Without this, freeing a tree ten thousand levels deep recurses as deep.
  std::vector<SyntaxTree> pending = std::move(operands);
  while (!pending.empty()) {
    SyntaxTree node = std::move(pending.back());
    pending.pop_back();
    if (node.use_count() == 1) {
      // The last owner: take its operands before it goes (made non-const by
      // make_node, so changing it is allowed).
      auto& owned = const_cast<SyntaxNode&>(*node);
      for (auto& o : owned.operands) pending.push_back(std::move(o));
      owned.operands.clear();
    }
  }
}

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

namespace {

// The parser nests at most 256 levels; a deeper tree (read off GiNaC) is
// taken as not constant rather than recursed through.
constexpr int max_constant_depth = 512;

std::optional<cln::cl_RA> constant_at(const SyntaxNode& e, int depth) {
  if (depth > max_constant_depth) return std::nullopt;
  const auto operand_constant = [depth](const SyntaxNode& o) { return constant_at(o, depth + 1); };
  switch (e.kind) {
    case SyntaxNode::Kind::number:
      return e.number;
    case SyntaxNode::Kind::negate: {
      auto v = operand_constant(*e.operands.front());
      if (!v) return std::nullopt;
      return -*v;
    }
    case SyntaxNode::Kind::reciprocal: {
      auto v = operand_constant(*e.operands.front());
      if (!v || cln::zerop(*v)) return std::nullopt;
      return cln::recip(*v);
    }
    case SyntaxNode::Kind::sum:
    case SyntaxNode::Kind::product: {
      const bool sum = e.kind == SyntaxNode::Kind::sum;
      cln::cl_RA total = sum ? 0 : 1;
      for (const auto& o : e.operands) {
        auto v = operand_constant(*o);
        if (!v) return std::nullopt;
        total = sum ? total + *v : total * *v;
      }
      return total;
    }
    case SyntaxNode::Kind::power: {
      auto base = operand_constant(*e.operands[0]);
      auto k = operand_constant(*e.operands[1]);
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

}  // namespace

std::optional<cln::cl_RA> rational_constant(const SyntaxNode& e) { return constant_at(e, 0); }

}  // namespace dc::expr
