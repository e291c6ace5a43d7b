// derivcheck_docs man|bash-completion: the man page or the bash completion,
// from the same definition of the command line as --help (cmake/Install.cmake
// runs it at build time).

#include <iostream>
#include <string>

#include "cli/bash_completion.hpp"
#include "cli/commands.hpp"
#include "cli/man_page.hpp"

int main(int argc, char** argv) {
  const std::string what = argc == 2 ? argv[1] : "";
  if (what != "man" && what != "bash-completion") {
    std::cerr << "usage: derivcheck_docs man|bash-completion\n";
    return 2;
  }
  CLI::App app{dc::cli::app_description, "derivcheck"};
  dc::cli::Action selected;
  dc::cli::configure_app(app, dc::cli::Streams{std::cout, std::cerr}, selected);
  if (what == "man") {
    dc::cli::write_man_page(app, std::cout);
  } else {
    dc::cli::write_bash_completion(app, std::cout);
  }
  return 0;
}
