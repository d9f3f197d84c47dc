// help_formatter.h — --help as Eclair prints it: each option with its value's name (N, PATH,
// vulkan|cpu) and its description wrapped, defaults stated in the description, none of CLI11's
// type or validator internals.
#pragma once

#include <CLI/CLI.hpp>

namespace eclair {

class HelpFormatter : public CLI::Formatter {
public:
    std::string make_option(const CLI::Option* option, bool positional) const override;
    std::string make_option_opts(const CLI::Option* option) const override;
    std::string make_subcommand(const CLI::App* command) const override;
};

}  // namespace eclair
