// sandpile-analyze: the analysis tool's entry point. Dispatches to a subcommand, prints
// errors as "sandpile-analyze: <message>" and returns 0 (success), 1 (bad input, failed
// analysis) or 2 (bad command line).
#include "app/cli.hpp"
#include "app/commands.hpp"
#include "app/help.hpp"

#include <exception>
#include <iostream>
#include <map>

int main(int argc, char **argv)
{
  using namespace sandpile;
  const std::vector<std::string> all(argv + 1, argv + argc);
  if (all.empty()) {
    std::cerr << main_help();
    return 2;
  }
  const std::string command = all.front();
  std::vector<std::string> rest(all.begin() + 1, all.end());
  if (command == "--help" || command == "-h" || command == "help") {
    if (rest.empty()) {
      std::cout << main_help();
      return 0;
    }
    if (command_help(rest.front()).empty()) {
      std::cerr << "sandpile-analyze help: unknown command '" << rest.front()
                << "' (try: sandpile-analyze --help)\n";
      return 2;
    }
    std::cout << command_help(rest.front());
    return 0;
  }
  if (command == "--version") {
    std::cout << "sandpile-analyze " << SANDPILE_VERSION << "\n";
    return 0;
  }
  const std::map<std::string, int (*)(const std::vector<std::string> &)> commands = {
      {"all", command_all},
      {"spectrum", command_spectrum},
      {"switching", command_switching},
      {"avalanches", command_avalanches},
      {"archive", command_archive},
      {"recompute", command_recompute},
      {"sweep", command_sweep},
      {"snapshot", command_snapshot},
      {"movie", command_movie}};
  const auto it = commands.find(command);
  if (it == commands.end()) {
    std::cerr << "sandpile-analyze: unknown command '" << command
              << "' (try: sandpile-analyze --help)\n";
    return 2;
  }
  for (const auto &a : rest)
    if (a == "--help" || a == "-h") {
      std::cout << command_help(command);
      return 0;
    }
  try {
    return it->second(rest);
  } catch (const cli::UsageError &e) {
    std::cerr << "sandpile-analyze " << command << ": " << e.what() << "\n(see: sandpile-analyze "
              << command << " --help)\n";
    return 2;
  } catch (const std::exception &e) {
    std::cerr << "sandpile-analyze " << command << ": error: " << final_names(e.what()) << "\n";
    return 1;
  }
}
