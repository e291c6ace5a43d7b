#include "trig/budget.hpp"

#include <sstream>
#include <utility>

namespace dc::trig {

WorkPool::WorkPool(std::uint64_t units, std::optional<std::chrono::milliseconds> time_limit,
                   std::string scope)
    : limit_(units),
      time_limit_(time_limit),
      deadline_(std::chrono::steady_clock::now() +
                time_limit.value_or(std::chrono::milliseconds{0})),
      scope_(std::move(scope)) {}

void WorkPool::refuse(const char* what) const {
  throw BudgetExceeded("total work budget of " + std::to_string(limit_) + " units for " + scope_ +
                       " exceeded by " + what + " (raise it with --max-total-work)");
}

void WorkPool::charge(std::uint64_t units, const char* what) {
  if (units > limit_ - spent_) refuse(what);
  if (time_limit_ && std::chrono::steady_clock::now() >= deadline_) {
    std::ostringstream seconds;
    seconds << static_cast<double>(time_limit_->count()) / 1000;
    throw BudgetExceeded("time limit of " + seconds.str() + " s for " + scope_ + " reached at " +
                         what +
                         " (raise it with --time-limit; the verdict now depends on the machine)");
  }
  spent_ += units;
}

}  // namespace dc::trig
