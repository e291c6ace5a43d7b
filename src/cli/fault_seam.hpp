#pragma once
// The one place a test can make a worker process crash, to show that a
// crashed worker is reported for its task (exit 70) while the others finish.
// As trig/fault_seam.hpp: a weak declaration defined only by the test-only
// library tests/support/fault_injection.cpp, so build/derivcheck has a null
// hook and no way to crash on purpose.

#include <cstddef>

namespace dc::cli::fault_seam {

/// Defined only by the test-only fault-injection library.
[[gnu::weak]] bool worker_should_crash(std::size_t task);

/// True when a test program has asked for the worker of `task` to abort.
[[nodiscard]] inline bool worker_crash_injected(std::size_t task) {
  return worker_should_crash != nullptr && worker_should_crash(task);
}

}  // namespace dc::cli::fault_seam
