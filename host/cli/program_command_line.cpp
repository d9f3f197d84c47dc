#include "cli/program_command_line.h"

#include <algorithm>
#include <cctype>
#include <iostream>
#include <memory>

#include "cli/build_version.h"
#include "cli/help_formatter.h"
#include "cli/help_pages.h"
#include "cli/name_suggestion.h"
#include "cli/number_check.h"
#include "render_limits.h"

namespace eclair {
namespace {

std::string lowercase(std::string text) {
    std::transform(text.begin(), text.end(), text.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    return text;
}

// Every spelling of the command's options: "--spp", "-o", "--output", "--help".
std::vector<std::string> optionSpellings(const CLI::App& command) {
    std::vector<std::string> names;
    for (const CLI::Option* option : command.get_options()) {
        for (const std::string& n : option->get_lnames()) names.push_back("--" + n);
        for (const std::string& n : option->get_snames()) names.push_back("-" + n);
    }
    return names;
}

std::vector<std::string> commandNames(const std::vector<CLI::App*>& commands) {
    std::vector<std::string> names;
    for (const CLI::App* c : commands) names.push_back(c->get_name());
    return names;
}

std::string joined(const std::vector<std::string>& names, const std::string& separator) {
    std::string out;
    for (const std::string& n : names) out += (out.empty() ? "" : separator) + n;
    return out;
}

// CLI11's messages start with a capitalised word ("Could not convert ..."); ours do not. Names
// ("SCENE is required", "B is required") stay as they are.
std::string uncapitalised(std::string message) {
    const std::string word = message.substr(0, message.find(' '));
    const bool capitalised = word.size() > 1 && std::isupper(static_cast<unsigned char>(word[0])) &&
                             std::all_of(word.begin() + 1, word.end(), [](unsigned char c) { return std::islower(c); });
    if (capitalised) message[0] = char(std::tolower(static_cast<unsigned char>(message[0])));
    return message;
}

}  // namespace

std::string versionLine(const std::string& program) {
    return program + " " + buildVersion() + " (git " + buildRevision() + ")";
}

ProgramCommandLine::ProgramCommandLine(std::string program, const std::string& description,
                                       std::function<std::string()> deviceVersion)
    : program_(std::move(program)), app_(description, program_) {
    auto formatter = std::make_shared<HelpFormatter>();
    formatter->label("SUBCOMMAND", "COMMAND");
    app_.formatter(formatter);
    app_.set_help_flag("-h,--help", "Print this help and exit");
    const std::string name = program_;
    app_.set_version_flag("--version", [name, deviceVersion] {
        std::string text = versionLine(name);
        if (deviceVersion) text += "\n" + deviceVersion();
        return text;
    }, "Print the version, the git revision and the Vulkan device, and exit");
    app_.require_subcommand(0, 1);
    app_.allow_extras();  // an unknown option before the command is reported by parse, with a suggestion
}

CLI::App* ProgramCommandLine::addCommand(const std::string& name, const std::string& description) {
    CLI::App* command = app_.add_subcommand(name, description);
    command->group("Commands");
    command->allow_extras();  // unknown arguments are reported by leftoverProblem, with a suggestion
    command->set_help_flag("-h,--help", "Print this help and exit");
    commands_.push_back(command);
    return command;
}

void ProgramCommandLine::setExitStatus(const std::string& text) {
    exitStatus_ = text;
    app_.footer(text);
}

const CLI::App* ProgramCommandLine::command() const {
    for (const CLI::App* c : commands_) {
        if (c->parsed()) return c;
    }
    return nullptr;
}

int ProgramCommandLine::usageError(const std::string& message, const CLI::App* where) const {
    const std::string help = where ? program_ + " " + where->get_name() + " --help" : program_ + " --help";
    std::cerr << program_ << ": error: " << message << "\n" << program_ << ": see '" << help << "'\n";
    return 1;
}

std::string ProgramCommandLine::leftoverProblem(const CLI::App& command) const {
    const std::vector<std::string> left = command.remaining();
    if (left.empty()) return "";
    const std::string& first = left.front();
    if (first.size() > 1 && first[0] == '-') {
        const std::string option = first.substr(0, first.find('='));
        return "unknown option '" + option + "' for '" + program_ + " " + command.get_name() + "'" +
               didYouMean(option, optionSpellings(command));
    }
    return "unexpected argument '" + first + "'";
}

std::optional<int> ProgramCommandLine::parse(int argc, const char* const* argv) {
    // The command comes first: check it here, before CLI11 reads the rest as its arguments.
    const std::vector<std::string> names = commandNames(commands_);
    if (argc < 2) return usageError("no command given; expected one of " + joined(names, ", "), nullptr);
    const std::string first = argv[1];
    if (argc == 2 && first == "--man-page") {
        std::cout << manPage({app_, program_, versionLine(program_), exitStatus_, choices_});
        return 0;
    }
    if (argc == 2 && first == "--bash-completion") {
        std::cout << bashCompletion({app_, program_, versionLine(program_), exitStatus_, choices_});
        return 0;
    }
    if (first.empty() || first[0] != '-') {
        if (std::find(names.begin(), names.end(), first) == names.end()) {
            return usageError("unknown command '" + first + "'" + didYouMean(first, names), nullptr);
        }
    }
    try {
        app_.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        if (e.get_exit_code() == 0) return app_.exit(e);  // --help, --version: printed to stdout
        const CLI::App* where = nullptr;
        for (const CLI::App* c : commands_) where = c->parsed() ? c : where;
        return usageError(uncapitalised(e.what()), where);
    }
    if (!app_.remaining().empty()) {  // before the command: only --help and --version belong there
        const std::string option = app_.remaining().front();
        return usageError("unknown option '" + option + "' for '" + program_ + "'" + didYouMean(option, optionSpellings(app_)),
                          nullptr);
    }
    const CLI::App* parsed = command();
    if (!parsed) return usageError("no command given; expected one of " + joined(names, ", "), nullptr);
    if (std::string problem = leftoverProblem(*parsed); !problem.empty()) return usageError(problem, parsed);
    return std::nullopt;
}

CLI::Option* ProgramCommandLine::addChoiceOption(CLI::App* command, const std::string& name,
                                                 const std::vector<std::string>& choices,
                                                 std::function<void(const std::string&)> set, const std::string& description) {
    CLI::Option* option = command->add_option_function<std::string>(name, std::move(set), description);
    option->check(CLI::Validator(
        [choices](std::string& value) -> std::string {
            value = lowercase(value);
            if (std::find(choices.begin(), choices.end(), value) != choices.end()) return "";
            return "'" + value + "' is not one of " + joined(choices, ", ") + didYouMean(value, choices);
        },
        ""));
    option->option_text(joined(choices, "|"));
    choices_[option] = choices;
    return option;
}

CLI::Option* addDeviceOption(CLI::App* command, std::string& device) {
    return command->add_option("--device", device,
                               "Vulkan device: an index from 'eclair devices' or a case-insensitive substring of its "
                               "name (default: the first discrete GPU, else integrated, else virtual, lavapipe last)")
        ->option_text("INDEX|NAME");
}

CLI::Option* addThreadsOption(CLI::App* command, unsigned& threads, const std::string& description) {
    return command->add_option("--threads", threads, description + " (default 0: one per hardware thread)")
        ->check(integerIn(0, 1024))
        ->option_text("N");
}

void addImageSizeOptions(CLI::App* command, SceneOverrides& overrides, const std::string& overridden) {
    command->add_option("--width", overrides.width, "Image width in pixels, 1 to 16384 (default: " + overridden + "'s image.width)")
        ->check(integerIn(1, gpu::kMaxImageSide))
        ->option_text("W");
    command->add_option("--height", overrides.height, "Image height in pixels, 1 to 16384 (default: " + overridden + "'s image.height)")
        ->check(integerIn(1, gpu::kMaxImageSide))
        ->option_text("H");
}

}  // namespace eclair
