// The real command line, with the normal form deliberately broken: it reports
// every difference as zero. The modular check must catch this, so every
// `prove` of a false identity exits 70. Built only for the tests.

#include <iostream>

#include "cli/app.hpp"
#include "support/fault_injection.hpp"

int main(int argc, char** argv) {
  dc::trig::testing::inject_fault(dc::trig::testing::Fault::normal_form_says_zero);
  return dc::cli::run(argc, argv, std::cout, std::cerr);
}
