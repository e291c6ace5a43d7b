#pragma once
// The kernel's results: verdicts of claims, steps and derivations. Each type
// has a private constructor and one friend, the kernel's ResultMaker, so no
// reporter can make a PROVED claim the kernel did not prove.

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <ginac/ginac.h>

#include "derivation/model.hpp"
#include "expr/symbol_table.hpp"
#include "sphere/construction.hpp"
#include "sphere/rules.hpp"
#include "trig/verdict.hpp"

namespace dc::kernel {

using trig::Verdict;

namespace detail {
class ResultMaker;
}

/// What a claim is about, for reporters that group or style them.
enum class ClaimKind {
  side,            ///< a claimed arc of the triangle
  angle,           ///< a claimed spherical angle
  right_angle,     ///< a claimed right angle
  pole,            ///< a claimed pole and equator
  hypothesis,      ///< a hypothesis of the rule, checked against the geometry
  instance,        ///< the written instance is the rule applied to the claims
  simplification,  ///< the instance simplifies to the stated result
  geometry,        ///< the result is the target's cosine in the construction
  matrix,          ///< the result is the matrix-product element
  setup,           ///< a matrix or plane rotation of the other methods
  structure,       ///< the step's labels fit together (target, arc, triangle)
};

/// One shifted sine or cosine of a step's instance replaced by its exact
/// value, e.g. cos(90deg + phi) = -sin(phi), proved by the kernel.
struct Rewrite {
  GiNaC::ex from;
  GiNaC::ex to;
  cln::cl_RA pi_multiple;  ///< the shift of the angle, in units of pi
};

/// How one check of a claim came out: what was compared with what, by
/// which procedure. The kernel says nothing in words; report/claim_message.*
/// words each kind (docs/architecture.md, "From the kernel to the report").
/// `points` are the labels the kind names, in the order given at each kind.
enum class FindingKind {
  note,                   ///< not yet structured: `note` holds the kernel's words
  construction_built,     ///< every point built exactly (Rodrigues' formula)
  construction_failed,    ///< `detail`: why, in the sphere or trig layer's words
  construction_missing,   ///< a step's checks need the construction, not built
  domain_invalid,         ///< `detail`: why the declared domains are not a box
  side_cosine,            ///< points {A, B}: cos(claimed) against `given` = A.B;
                          ///< `normal_form` = cos(claimed) normalized, when refuted
  range,                  ///< `claimed` in [0°, 180°] over the domain: `range`
  right_angle,            ///< points {A, C, B}: A.B against (C.A)(C.B) = `given`
  angle_is_right,         ///< points {A, C, B}: `claimed` is 90°, so N = 0, where
                          ///< N = A.B - (C.A)(C.B)
  angle_with_sides,       ///< points {A, C, B}: cos(claimed) sin CA sin CB against N;
                          ///< `sides` = CA, CB
  angle_squares,          ///< points {A, C, B}: cos^2(claimed) sin^2 CA sin^2 CB
                          ///< against N^2 (refutes only)
  angle_or_supplement,    ///< points {A, C, B}: the squares hold, so `claimed` or
                          ///< its supplement
  angle_undecided,        ///< points {A, C, B}: the squares were not decided
  pole,                   ///< points {P}: each point of the equator is 90° from P
  pole_point,             ///< points {P, Q}: P.Q = 0 failed
  target_arc,             ///< points {A, B, new axis, old axis}; `label` the target
  triangle_side,          ///< points {third vertex} when the arc is a side, else {}
  identity,               ///< `claimed` = `given`, the decider's words only
  construction_gives,     ///< `claimed` against `given`, the construction's cosine
  reference_gives,        ///< `claimed` against `given`, the product of rotations;
                          ///< `label` the reference convention
  reference_missing,      ///< `label` the convention (empty: none declared),
                          ///< `detail` why it could not be computed
  rule_unknown,           ///< `label` the rule as written
  right_triangle,         ///< points {A, B, C}: A.B against (C.A)(C.B), right angle at C
  right_angle_unstated,   ///< points {C}: the rule's right angle not claimed;
                          ///< `construction_proves` whether it holds
  angle_unstated,         ///< points {A, C, B}: the rule's angle at C not claimed
  angle_not_enclosed,     ///< points {A, C, B, X, Y}: the angle XCY is not at AB's opposite
  angle_enclosed,         ///< points {A, C, B, X, Y}: the angle XCY is enclosed by CA, CB
  great_circle,           ///< points {A, B, C}: det(A, B, C) = 0
  great_circle_unstated,  ///< points {A, B, C}: not stated by a pole claim
  between_unstated,       ///< points {A, B}, `between`; `given` the arc AB it implies
  between_claimed,        ///< points {A, B}; `claimed` the step's AB, `given` the
                          ///< arc implied (equal or not)
  rule_instance,          ///< the instance against the rule applied: `instance`
  target_vertex,          ///< points {C, X}: the target angle's vertex C against the
                          ///< triangle's vertex X opposite the arc (proved when equal)
  target_angle_cosine,    ///< points {A, C, B}: `claimed` (the result) sin CA sin CB
                          ///< against N = `given`; `sides` = CA, CB
  target_from_value,      ///< points of the target; `label` its function; `sides`
                          ///< {its value, proved}; `claimed` the result against
                          ///< `given` = the function of the value
  target_value_unknown,   ///< points of the target; `label` its function: the value
                          ///< of the side (angle) is not known as a linear angle
  target_angle_sides,     ///< points {A, C, B}: a side CA or CB is not known as a
                          ///< linear angle, so cos C is not decided
  rule_for_target,        ///< `label` the rule: it gives the cosine of a side (the law
                          ///< of cosines also of an angle), not this target
  uses_step,              ///< `label` the step used, `detail` its verdict
                          ///< ("PROVED", ...; empty when no such earlier step)
};

/// A claimed value's range over the declared box, in units of pi.
struct RangeFacts {
  bool linear = false;  ///< false: not linear in the angles, so not checked
  bool strict = false;  ///< (0°, 180°) rather than [0°, 180°]
  cln::cl_RA low = 0;   ///< the corner values: equal when the value is constant
  cln::cl_RA high = 0;
};

/// The order an arc rule needs: `middle` lies between `from` and `to`.
struct Betweenness {
  std::string middle, from, to;
};

/// The rule applied to the step's claims, against the instance written.
struct RuleInstance {
  enum class Outcome {
    missing_side,    ///< points {C, X}: the side CX the rule needs is not claimed
    no_angle,        ///< points {C}: no angle at C is claimed
    missing_arcs,    ///< points {A, B, C}: the arcs AC and BC are not claimed
    same_formula,    ///< the rule gives exactly the instance
    equal_in_value,  ///< the rule gives an equal value, not the same formula
    differs,         ///< the rule gives another value
  };
  sphere::Rule rule = sphere::Rule::right_triangle;
  Outcome outcome = Outcome::missing_side;
  /// Right triangle: points {C, A, B}, inputs the legs CA, CB. Law of
  /// cosines: the same, inputs CA, CB and the angle. Arc rules: points
  /// {A, B, P, Q, C}, AB = PC +/- QC.
  std::vector<std::string> points;
  std::vector<GiNaC::ex> inputs;
  std::optional<GiNaC::ex> expected;  ///< what the rule gives
  /// The law of cosines read for the angle C: cos C = (cos AB - cos CA cos
  /// CB) / (sin CA sin CB); inputs CA, CB, AB.
  bool for_angle = false;
};

struct Finding {
  FindingKind kind = FindingKind::note;
  Verdict verdict = Verdict::unproved;
  std::vector<std::string> points;
  std::optional<GiNaC::ex> claimed;      ///< the claim's side of the comparison
  std::optional<GiNaC::ex> normal_form;  ///< `claimed` in the kernel's normal form
  std::optional<GiNaC::ex> given;        ///< the construction's or rule's side
  std::vector<GiNaC::ex> sides;          ///< the sides an angle was decided with
  bool construction_proves = false;
  std::string label;   ///< a name from the model (a target, a rule, a convention)
  std::string detail;  ///< a lower layer's account of a failure, in its words
  std::string note;    ///< the kernel's own words, for kinds not yet structured
  /// The identity decider's account (trig::IdentityVerdict::reason(), trig's
  /// words), when this finding was decided by it.
  std::optional<std::string> decider_reason;
  std::optional<RangeFacts> range;
  std::optional<Betweenness> between;
  std::optional<RuleInstance> instance;
};

/// A corrected claim the kernel offers: which field of the file to change
/// and to what.
struct Suggestion {
  enum class Field {
    angle_value,     ///< the claim's value, an angle: `value`
    expression,      ///< the stated expression (a result, an entry): `value`
    arc,             ///< the arc's points: `points`
    right_angle,     ///< a right-angle claim: `points`
    angle,           ///< an angle claim: `points`
    pole,            ///< a pole claim: `points` = {pole, equator...}
    arc_with_value,  ///< an arc claim with its value: `points`, `value`
    rule,            ///< the rule: `name`
    target,          ///< the target entry: `name`
  };
  Field field = Field::angle_value;
  std::optional<GiNaC::ex> value;
  std::vector<std::string> points;
  std::string name;
  /// PROVED: the kernel proved the corrected claim. UNPROVED: the claim to
  /// add (a hypothesis not stated, the rule's own instance), not a proof.
  Verdict verdict = Verdict::proved;
};

class [[nodiscard]] ClaimResult {
 public:
  /// Short statement, e.g. "side x*z*' = 90deg".
  [[nodiscard]] const std::string& what() const { return what_; }
  [[nodiscard]] ClaimKind kind() const { return kind_; }
  [[nodiscard]] Verdict verdict() const { return verdict_; }
  /// How it was decided, or for a failure what is wrong: one finding per
  /// check that bears on the verdict (report::claim_message words them).
  [[nodiscard]] const std::vector<Finding>& findings() const { return findings_; }
  /// Where in the file the claim stands.
  [[nodiscard]] const derivation::SourcePosition& position() const { return position_; }
  /// For REFUTED: a point in the domain where the claim fails.
  [[nodiscard]] const std::optional<trig::Counterexample>& counterexample() const {
    return counterexample_;
  }
  /// A corrected claim the kernel has checked.
  [[nodiscard]] const std::optional<Suggestion>& suggestion() const { return suggestion_; }
  /// For a failure that follows from an earlier failing claim of the same
  /// step (an instance built on a wrong side, say): that claim's index in
  /// the step's claims().
  [[nodiscard]] const std::optional<std::size_t>& consequence_of() const { return consequence_of_; }
  /// The symbols the findings' expressions are in (the derivation's, or the
  /// comparison's common table); null only for a claim not yet in a result.
  [[nodiscard]] const std::shared_ptr<const expr::SymbolTable>& symbols() const { return symbols_; }
  /// The claim of the model this result checks (a side, angle, right angle
  /// or pole a step states), else null. Points into CheckedDerivation::model().
  [[nodiscard]] const derivation::Claim* model_claim() const { return model_claim_; }

 private:
  friend class detail::ResultMaker;
  ClaimResult() = default;
  std::string what_;
  ClaimKind kind_ = ClaimKind::structure;
  Verdict verdict_ = Verdict::unproved;
  std::vector<Finding> findings_;
  derivation::SourcePosition position_;
  std::optional<trig::Counterexample> counterexample_;
  std::optional<Suggestion> suggestion_;
  std::optional<std::size_t> consequence_of_;
  std::shared_ptr<const expr::SymbolTable> symbols_;
  const derivation::Claim* model_claim_ = nullptr;
};

class [[nodiscard]] StepResult {
 public:
  [[nodiscard]] const std::string& id() const { return id_; }
  [[nodiscard]] const std::string& equation() const { return equation_; }
  [[nodiscard]] const std::string& target() const { return target_; }
  /// The stated result, printed deterministically in the expression syntax.
  [[nodiscard]] const std::string& result() const { return result_; }
  [[nodiscard]] const derivation::SourcePosition& position() const { return position_; }
  /// PROVED when every claim is; REFUTED when one is; UNPROVED otherwise.
  [[nodiscard]] Verdict verdict() const { return verdict_; }
  [[nodiscard]] const std::vector<ClaimResult>& claims() const { return claims_; }
  /// The spherical step of the model this result checks, else null. Points
  /// into CheckedDerivation::model().
  [[nodiscard]] const derivation::SphericalStep* spherical_step() const { return spherical_step_; }
  /// The middle line of the step's equation chain: each shifted sine and
  /// cosine of the instance by its exact value (deterministic order), each
  /// proved, and the rewritten instance, proved equal to the instance. Not
  /// part of the verdict (display only); empty and nullopt when nothing is
  /// shifted or a line was not proved.
  [[nodiscard]] const std::vector<Rewrite>& rewrites() const { return rewrites_; }
  [[nodiscard]] const std::optional<GiNaC::ex>& rewritten() const { return rewritten_; }

 private:
  friend class detail::ResultMaker;
  StepResult() = default;
  std::string id_, equation_, target_, result_;
  derivation::SourcePosition position_;
  Verdict verdict_ = Verdict::unproved;
  std::vector<ClaimResult> claims_;
  const derivation::SphericalStep* spherical_step_ = nullptr;
  std::vector<Rewrite> rewrites_;
  std::optional<GiNaC::ex> rewritten_;
};

/// One derivation file, checked.
class [[nodiscard]] CheckedDerivation {
 public:
  [[nodiscard]] const derivation::Derivation& model() const { return *model_; }
  [[nodiscard]] const std::string& file() const { return model_->file; }
  [[nodiscard]] Verdict verdict() const { return verdict_; }
  /// Claims about the derivation as a whole: the construction, the
  /// elementary matrices, the plane rotations.
  [[nodiscard]] const std::vector<ClaimResult>& setup() const { return setup_; }
  /// The setup claims combined (UNPROVED when there are none).
  [[nodiscard]] Verdict setup_verdict() const { return setup_verdict_; }
  [[nodiscard]] const std::vector<StepResult>& steps() const { return steps_; }
  /// The a_ij this derivation states, [row][column], where it states them.
  [[nodiscard]] const std::array<std::array<std::optional<GiNaC::ex>, 3>, 3>& matrix() const {
    return matrix_;
  }
  /// Work units its proofs drew from the file's total (--max-total-work).
  [[nodiscard]] std::uint64_t work_spent() const { return work_spent_; }
  /// A spherical derivation's points, exact, as the kernel built them once
  /// (empty for the other methods). When a point could not be built: the
  /// points before it, and construction_failure() says why.
  [[nodiscard]] const sphere::Construction& construction() const { return construction_; }
  [[nodiscard]] const std::string& construction_failure() const { return construction_failure_; }

 private:
  friend class detail::ResultMaker;
  CheckedDerivation() = default;
  std::shared_ptr<const derivation::Derivation> model_;
  Verdict verdict_ = Verdict::unproved;
  Verdict setup_verdict_ = Verdict::unproved;
  std::vector<ClaimResult> setup_;
  std::vector<StepResult> steps_;
  std::array<std::array<std::optional<GiNaC::ex>, 3>, 3> matrix_;
  std::uint64_t work_spent_ = 0;
  sphere::Construction construction_;
  std::string construction_failure_;
};

/// The methods compared entry by entry: a_ij of every derivation stating it.
class [[nodiscard]] Comparison {
 public:
  [[nodiscard]] const std::string& entry() const { return entry_; }  ///< "a11"
  /// The rotation convention compared, e.g. "xyz intrinsic (omega, phi, kappa)";
  /// empty for derivations that declare no reference.
  [[nodiscard]] const std::string& matrix() const { return matrix_; }
  /// (method, value printed) for each derivation stating the entry.
  [[nodiscard]] const std::vector<std::pair<std::string, std::string>>& values() const {
    return values_;
  }
  [[nodiscard]] const ClaimResult& claim() const { return *claim_; }

 private:
  friend class detail::ResultMaker;
  Comparison() = default;
  std::string entry_;
  std::string matrix_;
  std::vector<std::pair<std::string, std::string>> values_;
  std::shared_ptr<ClaimResult> claim_;
};

/// The verdict of a whole verification: every derivation checked and every
/// comparison of the methods, combined by trig::combine. Never PROVED when
/// nothing was checked, or when a file given could not be checked. The exit
/// codes of `verify` and `report` are taken from it.
class [[nodiscard]] OverallVerdict {
 public:
  [[nodiscard]] Verdict verdict() const { return verdict_; }
  [[nodiscard]] bool proved() const { return verdict_ == Verdict::proved; }

 private:
  friend class detail::ResultMaker;
  OverallVerdict() = default;
  Verdict verdict_ = Verdict::unproved;
};

}  // namespace dc::kernel
