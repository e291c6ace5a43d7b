#pragma once
// Test-only fault injection, used by the derivcheck_fault_injected test
// binary and the decider's tests to show that a wrong normal form is caught by
// the modular check and reported as an internal error. This library is linked
// only into test programs; build/derivcheck has no definition of the hook.

namespace dc::trig::testing {

enum class Fault {
  none,
  normal_form_says_zero,  ///< every difference normalizes to 0
};

void inject_fault(Fault fault);

}  // namespace dc::trig::testing
