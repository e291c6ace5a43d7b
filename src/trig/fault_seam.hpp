#pragma once
// Internal to trig: the one place a test can break the normal form, to show
// that the modular check catches a wrong one (exit 70). The hook is a weak
// declaration with no definition in src/: only the test-only library
// tests/support/fault_injection.cpp defines it, so a binary without that
// library (build/derivcheck) has a null hook and no way to inject a fault.

namespace dc::trig::fault_seam {

/// Defined only by the test-only fault-injection library.
[[gnu::weak]] bool normal_form_says_zero();

/// True when a test program has asked for every difference to normalize to 0.
[[nodiscard]] inline bool normal_form_fault_injected() {
  return normal_form_says_zero != nullptr && normal_form_says_zero();
}

}  // namespace dc::trig::fault_seam
