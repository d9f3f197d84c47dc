// program_command_line.h — what eclair and eclair-lab share on their command lines: CLI11 set up
// with Eclair's help, --version, usage errors as "<program>: error: ..." with exit status 1 and a
// did-you-mean for misspelt commands, options and choices, and the options both programs take.
#pragma once

#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "scene/scene_overrides.h"

namespace eclair {

class ProgramCommandLine {
public:
    // `deviceVersion` adds the Vulkan device's line to --version; it must not throw.
    ProgramCommandLine(std::string program, const std::string& description, std::function<std::string()> deviceVersion);

    // A subcommand, printed in the help in the order added.
    CLI::App* addCommand(const std::string& name, const std::string& description);

    // The text closing --help and the man page's EXIT STATUS.
    void setExitStatus(const std::string& text);

    // An option taking one of `choices` (case-insensitive) and handing it to `set`; a value
    // outside them is refused with a did-you-mean. The help shows them as "a|b|c", the shell
    // completion offers them.
    CLI::Option* addChoiceOption(CLI::App* command, const std::string& name, const std::vector<std::string>& choices,
                                 std::function<void(const std::string&)> set, const std::string& description);

    // Parses argv. Returns the exit status when parsing finished the work (0 after --help,
    // --version, or --man-page and --bash-completion, which print what the install ships:
    // help_pages.h) or failed (1, the error printed to stderr); std::nullopt to go on.
    std::optional<int> parse(int argc, const char* const* argv);

    // The parsed subcommand (nullptr before parse).
    const CLI::App* command() const;

    const std::string& program() const { return program_; }

    // Prints "<program>: error: <message>" and where to read the help of `where` (the program's
    // when null); returns 1.
    int usageError(const std::string& message, const CLI::App* where) const;

private:
    // The error for what a parsed command left unclaimed ("" when nothing).
    std::string leftoverProblem(const CLI::App& command) const;

    std::string program_;
    CLI::App app_;
    std::vector<CLI::App*> commands_;
    std::map<const CLI::Option*, std::vector<std::string>> choices_;
    std::string exitStatus_;
};

// "eclair 0.1.0 (git 1a2b3c4d5e6f)": the project version and the revision it was built from.
std::string versionLine(const std::string& program);

// --device, --threads, --width and --height, as both programs take them.
CLI::Option* addDeviceOption(CLI::App* command, std::string& device);
CLI::Option* addThreadsOption(CLI::App* command, unsigned& threads, const std::string& description);
void addImageSizeOptions(CLI::App* command, SceneOverrides& overrides, const std::string& overridden);

}  // namespace eclair
