#include "cli/app.hpp"

#include <algorithm>
#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include "cli/commands.hpp"
#include "cli/exit_codes.hpp"
#include "cli/version.hpp"
#include "expr/source_position.hpp"
#include "trig/internal_error.hpp"

namespace dc::cli {
namespace {

// CLI11 reads an argument such as '-sin(x)' as the short option -s. Before
// parsing, move every argument that is not one of the subcommand's options
// (nor an option's value) behind "--", so expressions may start with '-'.
std::vector<std::string> separate_positionals(CLI::App& app, int argc, const char* const* argv) {
  std::vector<std::string> args(argv, argv + argc);
  std::size_t first = 1;
  CLI::App* command = nullptr;
  for (; first < args.size(); ++first) {
    if (args[first] == "--") return args;
    try {
      command = app.get_subcommand(args[first]);
      break;
    } catch (const CLI::OptionNotFound&) {
      continue;  // a top-level option such as --version
    }
  }
  if (command == nullptr) return args;
  std::vector<std::string> options{args.begin(),
                                   args.begin() + static_cast<std::ptrdiff_t>(first) + 1};
  std::vector<std::string> positionals;
  for (std::size_t i = first + 1; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "--") {
      positionals.insert(positionals.end(), args.begin() + static_cast<std::ptrdiff_t>(i) + 1,
                         args.end());
      break;
    }
    const std::string name = a.substr(0, a.find('='));
    const CLI::Option* option =
        a.size() > 1 && a[0] == '-' ? command->get_option_no_throw(name) : nullptr;
    const bool help = a == "-h" || a == "--help";
    // "--word" is always meant as an option: an unknown one stays one, so
    // CLI11 reports it (exit 2). A lone "-x", "-sin(x)" is an expression.
    const bool long_option = a.rfind("--", 0) == 0;
    if (option == nullptr && !help && !long_option) {
      positionals.push_back(a);
      continue;
    }
    options.push_back(a);
    if (option != nullptr && option->get_items_expected_min() > 0 && name == a &&
        i + 1 < args.size()) {
      options.push_back(args[++i]);
    }
  }
  if (!positionals.empty()) {
    options.emplace_back("--");
    options.insert(options.end(), positionals.begin(), positionals.end());
  }
  return options;
}

}  // namespace

// rules_command.cpp; declared here rather than in commands.hpp, which every
// command includes.
void add_rules_command(CLI::App& app, Streams streams, Action& selected);

void configure_app(CLI::App& app, Streams streams, Action& selected) {
  app.require_subcommand(1);
  app.set_version_flag("--version", version_line());
  std::string footer = "Exit status:";
  for (const auto& [code, meaning] : exit_code_meanings) {
    footer += "\n  " + std::to_string(static_cast<int>(code)) + "  " + meaning;
  }
  app.footer(footer + "\n\nEach command has its own --help; man derivcheck has them all.");
  add_prove_command(app, streams, selected);
  add_matrix_command(app, streams, selected);
  add_verify_command(app, streams, selected);
  add_report_command(app, streams, selected);
  add_explain_command(app, streams, selected);
  add_identify_command(app, streams, selected);
  add_new_command(app, streams, selected);
  add_rules_command(app, streams, selected);
}

int run(int argc, const char* const* argv, std::ostream& out, std::ostream& err) {
  try {
    CLI::App app{app_description, "derivcheck"};
    Action selected;
    configure_app(app, Streams{out, err}, selected);
    try {
      std::vector<std::string> args = separate_positionals(app, argc, argv);
      std::reverse(args.begin(), args.end());
      args.pop_back();  // the program name
      app.parse(args);
    } catch (const CLI::ParseError& e) {
      const int code = app.exit(e, out, err);
      return code == 0 ? exit_ok : exit_usage;
    }
    if (!selected) return exit_usage;
    return selected();
  } catch (const trig::InternalError& e) {
    err << "derivcheck: internal error: " << e.what() << '\n';
    return exit_internal;
  } catch (const std::exception& e) {
    err << "derivcheck: internal error: unexpected exception: " << e.what() << '\n';
    return exit_internal;
  } catch (...) {
    err << "derivcheck: internal error: unknown exception\n";
    return exit_internal;
  }
}

}  // namespace dc::cli
