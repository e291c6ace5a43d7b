#include "trig/verdict.hpp"

#include <algorithm>

namespace dc::trig {

const char* to_string(Verdict v) {
  switch (v) {
    case Verdict::proved:
      return "PROVED";
    case Verdict::refuted:
      return "REFUTED";
    case Verdict::unproved:
      return "UNPROVED";
  }
  return "UNPROVED";
}

Verdict combine(std::span<const Verdict> verdicts) {
  const auto any = [&](Verdict v) {
    return std::find(verdicts.begin(), verdicts.end(), v) != verdicts.end();
  };
  if (any(Verdict::refuted)) return Verdict::refuted;
  if (verdicts.empty() || any(Verdict::unproved)) return Verdict::unproved;
  return Verdict::proved;
}

}  // namespace dc::trig
