// kinonav: one program, subcommands registered by their own source files (see CommandLine.h).

#include "CommandLine.h"

#include "kinonav/common/InputError.h"
#include "kinonav/pipeline/PipelinePlanners.h"

#include <exception>
#include <iostream>
#include <string>
#include <vector>

namespace {

void printOverview() {
  std::cout << "usage: kinonav <command> [options]\n\n"
               "Kinodynamic navigation planning for omnidirectional legged robots.\n\ncommands:\n";
  for (const auto& [name, c] : kinonav::cli::CommandTable::instance().commands()) {
    std::string left = "  " + name;
    left.resize(14, ' ');
    std::cout << left << c.summary << "\n";
  }
  std::cout << "\nRun 'kinonav <command> --help' for a command's options.\n"
               "Exit codes: 0 ok, 1 internal error, 2 bad input or usage, 3 no solution.\n";
}

}  // namespace

int main(int argc, char** argv) {
  using namespace kinonav::cli;
  kinonav::registerPipelinePlanners();  // teb_refine, geometric_teb_refine for every command
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty() || args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
    printOverview();
    return args.empty() ? kExitBadInput : kExitOk;
  }
  const auto& commands = CommandTable::instance().commands();
  const auto it = commands.find(args[0]);
  if (it == commands.end()) {
    std::cerr << "kinonav: unknown command '" << args[0] << "' (run 'kinonav --help' for the list)\n";
    return kExitBadInput;
  }
  args.erase(args.begin());
  return runWithExitCodes("kinonav " + it->first, [&] { return it->second.run(args); });
}
