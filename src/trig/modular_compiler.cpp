#include <algorithm>
#include <ostream>
#include <stdexcept>
#include <streambuf>

#include <cln/integer_io.h>
#include <cln/rational.h>

#include "trig/modular_program.hpp"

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

namespace dc::trig::detail {

using GiNaC::ex;

namespace {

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

}  // namespace

void reject(const expr::SyntaxNode& where, const std::string& why) {
  throw NotEvaluable{describe(where.value) + ": " + why};
}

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
      case Kind::sqrt:
        if (!expr::rational_constant(*e.operands.front())) {
          children.push_back(e.operands.front().get());
        }
        break;
      case Kind::power: {
        const SyntaxNode& base = *e.operands[0];
        const std::optional<cln::cl_RA> k = expr::rational_constant(*e.operands[1]);
        if (!k) reject(e, "symbolic exponent");
        if (cln::denominator(*k) == 2 && !expr::rational_constant(base)) {
          children.push_back(&base);
        } else if (cln::denominator(*k) == 1) {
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
        case Kind::sqrt:
          node = children.empty() ? leaf(e) : root_of(e, *children.front());
          break;
        case Kind::power:
          if (!children.empty() &&
              cln::denominator(*expr::rational_constant(*e.operands[1])) == 2) {
            // b^(k/2) = sqrt(b)^k: the root (a node of no written position), then the power.
            const Node base_root = root_of(e, *children.front());
            nodes.push_back(base_root);
            node.op = Op::power;
            node.index = nodes.size() - 1;
            node.count = exponents.size();
            exponents.push_back(cln::numerator(*expr::rational_constant(*e.operands[1])));
            break;
          }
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

Node Compiler::root_of(const SyntaxNode& whole, const SyntaxNode& radicand) {
  Node node;
  node.op = Op::root;
  node.index = node_of_.at(&radicand);
  const auto same = [&](const GiNaC::ex& r) { return r.is_equal(radicand.value); };
  const auto known = std::find_if(root_classes.begin(), root_classes.end(), same);
  node.count = static_cast<std::size_t>(known - root_classes.begin());
  if (known == root_classes.end()) {
    if (root_classes.size() == max_root_classes) {
      reject(whole, "more than " + std::to_string(max_root_classes) +
                        " distinct square roots of non-constants");
    }
    root_classes.push_back(radicand.value);
  }
  return node;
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

}  // namespace dc::trig::detail
