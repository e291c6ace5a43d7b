#include "methods/questions.hpp"

#include <algorithm>

namespace dc::methods {

trig::Verdict Question::verdict() const {
  std::vector<trig::Verdict> verdicts;
  for (const auto* c : claims) verdicts.push_back(c->verdict());
  return trig::combine(verdicts);
}

std::vector<Question> group_questions(const MatrixClaims& claims) {
  std::vector<Question> questions;
  for (const auto& g : claims.groups()) {
    Question q{g.statement(), {}};
    for (const auto& c : g.claims()) q.claims.push_back(&c);
    questions.push_back(std::move(q));
  }
  return questions;
}

std::vector<Question> claim_questions(const MatrixClaims& claims) {
  std::vector<Question> questions;
  for (const auto* c : claims.claims()) questions.push_back({c->statement(), {c}});
  return questions;
}

std::vector<Question> inverse_questions(const InverseFormulas& f) {
  std::vector<Question> questions = claim_questions(f.structure);
  for (const auto& g : f.gimbal) {
    for (auto& q : claim_questions(g.entries)) questions.push_back(std::move(q));
    for (auto& q : group_questions(g.invariance)) questions.push_back(std::move(q));
  }
  return questions;
}

std::size_t proved_questions(const std::vector<Question>& questions) {
  return static_cast<std::size_t>(
      std::count_if(questions.begin(), questions.end(),
                    [](const Question& q) { return q.verdict() == trig::Verdict::proved; }));
}

}  // namespace dc::methods
