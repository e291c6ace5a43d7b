#include "trig/written_domain.hpp"

#include <unordered_set>

namespace dc::trig {
namespace {

using expr::SyntaxNode;
using Kind = SyntaxNode::Kind;

void collect(const expr::SyntaxTree& root, bool left, WrittenDomain& domain) {
  std::unordered_set<const SyntaxNode*> seen;
  std::vector<const SyntaxNode*> stack{root.get()};
  // Pre-order with operands pushed in reverse, so conditions come in the
  // order they are written.
  while (!stack.empty()) {
    const SyntaxNode* node = stack.back();
    stack.pop_back();
    if (!seen.insert(node).second) continue;
    // A constant divisor is nonzero (the parser refuses division by zero).
    const auto add = [&](std::vector<WrittenCondition>& to, const SyntaxNode& what) {
      if (expr::rational_constant(what)) return;
      to.push_back(WrittenCondition{what.value, what.position, left});
    };
    switch (node->kind) {
      case Kind::reciprocal:
        add(domain.divisors, *node->operands.front());
        break;
      case Kind::tan: {
        const SyntaxNode& angle = *node->operands.front();
        domain.divisors.push_back(WrittenCondition{GiNaC::cos(angle.value), node->position, left});
        break;
      }
      case Kind::sqrt:
        if (!expr::rational_constant(*node->operands.front())) {
          add(domain.radicands, *node->operands.front());
        }
        break;
      case Kind::power: {
        const auto k = expr::rational_constant(*node->operands[1]);
        const SyntaxNode& base = *node->operands[0];
        if (k && cln::minusp(*k)) add(domain.divisors, base);
        if (k && cln::evenp(cln::denominator(*k)) && !expr::rational_constant(base)) {
          add(domain.radicands, base);
        }
        break;
      }
      default:
        break;
    }
    for (auto o = node->operands.rbegin(); o != node->operands.rend(); ++o)
      stack.push_back(o->get());
  }
}

}  // namespace

WrittenDomain written_domain(const expr::SyntaxTree& lhs, const expr::SyntaxTree& rhs) {
  WrittenDomain domain;
  collect(lhs, true, domain);
  collect(rhs, false, domain);
  return domain;
}

}  // namespace dc::trig
