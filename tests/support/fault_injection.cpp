#include "support/fault_injection.hpp"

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
