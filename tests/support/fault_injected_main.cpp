// The real command line, with the normal form deliberately broken: it reports
// every difference as zero. The modular check must catch this, so every
// `prove` of a false identity exits 70. With DERIVCHECK_TEST_CRASH_TASK=N
// set instead, the normal form is right and the worker process of task N
// aborts (cli/worker_pool.hpp). Built only for the tests.

#include <cstdlib>
#include <iostream>
#include <string>

#include "cli/app.hpp"
#include "support/fault_injection.hpp"

int main(int argc, char** argv) {
  if (const char* task = std::getenv("DERIVCHECK_TEST_CRASH_TASK")) {
    dc::cli::testing::crash_worker_of_task(std::stoul(task));
  } else {
    dc::trig::testing::inject_fault(dc::trig::testing::Fault::normal_form_says_zero);
  }
  return dc::cli::run(argc, argv, std::cout, std::cerr);
}
