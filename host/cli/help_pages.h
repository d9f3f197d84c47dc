// help_pages.h — what `cmake --install` ships beside each executable, generated from the same
// option definitions as its --help (the build runs `PROGRAM --man-page` and
// `PROGRAM --bash-completion`): a man page in roff and a bash completion script.
#pragma once

#include <map>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace eclair {

struct ProgramHelp {
    const CLI::App& app;   // the program, its subcommands and their options
    const std::string& program;
    std::string versionLine;
    const std::string& exitStatus;
    const std::map<const CLI::Option*, std::vector<std::string>>& choices;  // options with fixed values
};

// man(7) roff: NAME, SYNOPSIS, DESCRIPTION, one subsection per command with its arguments and
// options, OPTIONS, EXIT STATUS.
std::string manPage(const ProgramHelp& help);

// A bash completion function: commands, each command's options, the values of choice options,
// file names for PATH, DIR and positional arguments.
std::string bashCompletion(const ProgramHelp& help);

}  // namespace eclair
