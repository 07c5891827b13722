// The --help texts of sandpile-analyze and its subcommands.
#pragma once

#include <string>

namespace sandpile {

std::string main_help();
// Empty if there is no such command.
std::string command_help(const std::string &command);

} // namespace sandpile
