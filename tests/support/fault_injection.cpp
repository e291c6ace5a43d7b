#include "support/fault_injection.hpp"

#include <optional>

#include "cli/fault_seam.hpp"
#include "trig/fault_seam.hpp"

namespace dc::trig {
namespace {
// Process-wide on purpose: the fault-injected binary sets it once at start-up.
testing::Fault current_fault = testing::Fault::none;
}  // namespace

void testing::inject_fault(Fault fault) { current_fault = fault; }

// The definition the decider's weak declaration resolves to in test programs.
bool fault_seam::normal_form_says_zero() {
  return current_fault == testing::Fault::normal_form_says_zero;
}

}  // namespace dc::trig

namespace dc::cli {
namespace {
// Process-wide on purpose, as above: the task whose worker is to abort.
std::optional<std::size_t> crashing_task;
}  // namespace

void testing::crash_worker_of_task(std::size_t task) { crashing_task = task; }

// The definition the worker pool's weak declaration resolves to in test programs.
bool fault_seam::worker_should_crash(std::size_t task) { return crashing_task == task; }

}  // namespace dc::cli
