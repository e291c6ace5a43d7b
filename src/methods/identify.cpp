#include "methods/identify.hpp"

#include <algorithm>
#include <bit>
#include <stdexcept>
#include <utility>

#include "methods/conventions.hpp"
#include "trig/normal_form.hpp"
#include "trig/outside_fragment.hpp"

namespace dc::methods {
namespace {

using GiNaC::ex;

// The exact pre-filter for one table entry: is a candidate's entry (a
// polynomial in normal form over the bare angles) equal to it? Answers
// exactly; it only decides which candidates the decider sees.
class EntryFilter {
 public:
  EntryFilter(const ex& entry, const std::array<GiNaC::symbol, 3>& angles, std::uint64_t units)
      : entry_(entry), units_(units) {
    try {
      trig::Budget budget(units);
      const trig::NormalForm f = trig::normal_form(entry, budget);
      if (f.denominator.is_equal(ex(1)) && over_bare_angles(f.numerator, angles)) {
        normal_ = f.numerator;
        mode_ = Mode::compare_normal_forms;
      }
    } catch (const trig::OutsideFragment&) {
      mode_ = Mode::never_proved;
    } catch (const trig::BudgetExceeded&) {
      mode_ = Mode::never_proved;
    }
  }

  [[nodiscard]] bool equal(const ex& candidate) const {
    switch (mode_) {
      case Mode::compare_normal_forms:
        // Both sides are reduced polynomials in sin and cos of the same
        // angles: the normal form is unique, so equal means identical.
        return (normal_ - candidate).expand().is_zero();
      case Mode::normal_form_of_difference:
        try {
          trig::Budget budget(units_);
          return trig::normal_form(entry_ - candidate, budget).numerator.is_zero();
        } catch (const trig::OutsideFragment&) {
          return false;  // the decider would not prove it either
        } catch (const trig::BudgetExceeded&) {
          return false;  // nor this one; anything else is a bug and propagates
        }
      case Mode::never_proved:
        return false;
    }
    return false;
  }

 private:
  enum class Mode {
    compare_normal_forms,       ///< the entry's normal form uses the bare angles
    normal_form_of_difference,  ///< other base angles (x/2, ...) or a denominator
    never_proved,               ///< outside the fragment or over budget
  };

  // True when every sin and cos in `e` has one of the angles as its argument.
  static bool over_bare_angles(const ex& e, const std::array<GiNaC::symbol, 3>& angles) {
    if (GiNaC::is_a<GiNaC::function>(e)) {
      if (e.nops() != 1) return false;
      const ex& argument = e.op(0);
      return std::any_of(angles.begin(), angles.end(),
                         [&](const GiNaC::symbol& s) { return argument.is_equal(s); });
    }
    for (std::size_t i = 0; i < e.nops(); ++i)
      if (!over_bare_angles(e.op(i), angles)) return false;
    return true;
  }

  ex entry_;
  ex normal_;
  std::uint64_t units_;
  Mode mode_ = Mode::normal_form_of_difference;
};

// The passive matrix of each convention in three placeholder angles, computed
// once; a candidate substitutes the given angles (possibly negated) for them.
struct ConventionTemplate {
  std::string sequence;
  Convention convention;
  Matrix3 matrix;
};

class Templates {
 public:
  explicit Templates(std::uint64_t units) {
    trig::Budget budget(units);
    const std::vector<ex> slots(slots_.begin(), slots_.end());
    for (const auto sequence : three_axis_sequences()) {
      for (const Convention c : {Convention::intrinsic, Convention::extrinsic}) {
        templates_.push_back({std::string(sequence), c,
                              rotation_matrix(parse_sequence(sequence), slots, c, budget)});
      }
    }
  }

  // Entry (i, j) of the candidate's matrix in `angles`. The templates are
  // reduced polynomials in sin and cos of the placeholders; substituting
  // +-sin and cos of distinct angles keeps them reduced.
  [[nodiscard]] ex entry(const ConventionCandidate& c, const std::array<GiNaC::symbol, 3>& angles,
                         std::size_t i, std::size_t j) const {
    const auto& t = find(c);
    const ex& e = c.transposed ? t.matrix[j][i] : t.matrix[i][j];
    GiNaC::exmap values;
    for (std::size_t k = 0; k < 3; ++k) {
      const ex angle = angles[c.angle_of[k]];
      values[GiNaC::sin(slots_[k])] = c.negated[k] ? -GiNaC::sin(angle) : GiNaC::sin(angle);
      values[GiNaC::cos(slots_[k])] = GiNaC::cos(angle);
    }
    return e.subs(values, GiNaC::subs_options::no_pattern);
  }

 private:
  [[nodiscard]] const ConventionTemplate& find(const ConventionCandidate& c) const {
    for (const auto& t : templates_)
      if (t.sequence == c.sequence && t.convention == c.convention) return t;
    throw std::invalid_argument("not a sequence of three rotations: '" + c.sequence + "'");
  }

  std::array<GiNaC::symbol, 3> slots_{GiNaC::symbol("slot1"), GiNaC::symbol("slot2"),
                                      GiNaC::symbol("slot3")};
  std::vector<ConventionTemplate> templates_;
};

CandidateCheck decide_all(const ConventionCandidate& c, const Matrix3& table,
                          const std::array<GiNaC::symbol, 3>& angles, const Templates& templates,
                          const trig::IdentityDecider& decider) {
  CandidateCheck check{c, {}};
  for (std::size_t i = 0; i < 3; ++i) {
    for (std::size_t j = 0; j < 3; ++j) {
      const ex expected = templates.entry(c, angles, i, j);
      check.entries.push_back({i, j, table[i][j], expected, decider.decide(table[i][j], expected)});
    }
  }
  return check;
}

}  // namespace

std::size_t ConventionCandidate::negations() const {
  return static_cast<std::size_t>(std::count(negated.begin(), negated.end(), true));
}

bool CandidateCheck::all_proved() const {
  std::vector<trig::Verdict> verdicts;
  for (const auto& e : entries) verdicts.push_back(e.verdict.verdict());
  return entries.size() == 9 && trig::combine(verdicts) == trig::Verdict::proved;
}

std::vector<ConventionCandidate> candidate_order(bool negated_angles) {
  std::vector<ConventionCandidate> order;
  const unsigned most_negations = negated_angles ? 3 : 0;
  for (unsigned negations = 0; negations <= most_negations; ++negations) {
    for (const bool transposed : {false, true}) {
      for (const auto sequence : three_axis_sequences()) {
        for (const Convention c : {Convention::intrinsic, Convention::extrinsic}) {
          std::array<std::size_t, 3> order_of{0, 1, 2};
          do {
            for (unsigned mask = 0; mask < 8; ++mask) {
              if (static_cast<unsigned>(std::popcount(mask)) != negations) continue;
              ConventionCandidate candidate;
              candidate.sequence = std::string(sequence);
              candidate.convention = c;
              candidate.transposed = transposed;
              candidate.angle_of = order_of;
              for (std::size_t k = 0; k < 3; ++k) candidate.negated[k] = ((mask >> k) & 1u) != 0;
              order.push_back(std::move(candidate));
            }
          } while (std::next_permutation(order_of.begin(), order_of.end()));
        }
      }
    }
  }
  return order;
}

Matrix3 candidate_matrix(const ConventionCandidate& candidate,
                         const std::array<GiNaC::symbol, 3>& angles, trig::Budget& budget) {
  std::vector<ex> turns;
  for (std::size_t k = 0; k < 3; ++k) {
    const ex angle = angles[candidate.angle_of[k]];
    turns.push_back(candidate.negated[k] ? -angle : angle);
  }
  const Matrix3 passive =
      rotation_matrix(parse_sequence(candidate.sequence), turns, candidate.convention, budget);
  return candidate.transposed ? transpose(passive) : passive;
}

Identification identify(const Matrix3& table, const std::array<GiNaC::symbol, 3>& angles,
                        const IdentifyOptions& options) {
  const std::uint64_t units = options.decide.work_units;
  std::vector<EntryFilter> filters;
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = 0; j < 3; ++j) filters.emplace_back(table[i][j], angles, units);
  const Templates templates(units);
  const trig::IdentityDecider decider(options.decide);
  const std::vector<ConventionCandidate> candidates = candidate_order(options.negated_angles);

  Identification result;
  result.candidates_tried = candidates.size();
  // Entries that differ from the paper's table tend to differ in the first
  // row already: stop at the first unequal entry.
  const auto equal_entries = [&](const ConventionCandidate& c, bool stop_at_first) {
    std::size_t equal = 0;
    for (std::size_t k = 0; k < 9; ++k) {
      if (filters[k].equal(templates.entry(c, angles, k / 3, k % 3))) {
        ++equal;
      } else if (stop_at_first) {
        break;
      }
    }
    return equal;
  };
  for (const auto& c : candidates) {
    if (equal_entries(c, true) < 9) continue;
    CandidateCheck check = decide_all(c, table, angles, templates, decider);
    if (check.all_proved()) result.matches.push_back(std::move(check));
  }
  if (!result.matches.empty()) return result;

  const ConventionCandidate* best = nullptr;
  for (const auto& c : candidates) {
    const std::size_t equal = equal_entries(c, false);
    if (best == nullptr || equal > result.nearest_equal_entries) {
      best = &c;
      result.nearest_equal_entries = equal;
    }
  }
  result.nearest = decide_all(*best, table, angles, templates, decider);
  return result;
}

}  // namespace dc::methods
