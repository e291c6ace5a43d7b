#include "kernel/reference.hpp"

#include <stdexcept>

#include "kernel/result_maker.hpp"

namespace dc::kernel::detail {

ReferenceMatrix reference_matrix(const Context& context, std::vector<ClaimResult>& setup) {
  ReferenceMatrix r;
  const auto& model = context.model();
  if (!model.reference) {
    r.missing = "the derivation declares no reference convention";
    return r;
  }
  const auto& spec = *model.reference;
  std::string angle_names;
  std::vector<GiNaC::ex> angles;
  for (const auto& a : spec.angles) {
    angle_names += (angle_names.empty() ? "" : ", ") + a.text;
    if (auto s = model.symbols->find(a.text)) angles.emplace_back(*s);
  }
  r.description = spec.sequence.text + " " + spec.convention.text + ", passive, in " + angle_names;
  try {
    if (angles.size() != spec.angles.size()) throw std::invalid_argument("unknown angle");
    const auto axes = methods::parse_sequence(spec.sequence.text);
    const auto convention = spec.convention.text == "extrinsic" ? methods::Convention::extrinsic
                                                                : methods::Convention::intrinsic;
    trig::Budget budget = context.budget();
    r.matrix = methods::rotation_matrix(axes, angles, convention, budget);
  } catch (const std::exception& e) {
    r.missing = "the reference matrix (" + r.description + ") could not be computed: " + e.what();
    setup.push_back(ResultMaker::claim("reference matrix", ClaimKind::setup, spec.position,
                                       Verdict::unproved, r.missing));
  }
  return r;
}

ClaimResult reference_claim(const Context& context, const ReferenceMatrix& reference,
                            const std::string& target, std::size_t row, std::size_t column,
                            const GiNaC::ex& value, derivation::SourcePosition position) {
  const std::string what = "result = " + target + " of the matrix product";
  if (!reference.matrix) {
    return ResultMaker::claim(what, ClaimKind::matrix, position, Verdict::unproved,
                              reference.missing);
  }
  const GiNaC::ex& entry = (*reference.matrix)[row][column];
  return ResultMaker::claim(what, ClaimKind::matrix, position, context.decide(value, entry),
                            "the product of elementary rotations (" + reference.description +
                                ") gives " + context.show(entry));
}

}  // namespace dc::kernel::detail
