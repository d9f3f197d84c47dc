#include "cli/help_formatter.h"

#include <sstream>

namespace eclair {
namespace {

constexpr std::size_t kNameColumn = 30;   // descriptions start here
constexpr std::size_t kLineWidth = 100;   // and wrap before this

// "  NAME ... DESCRIPTION", the description wrapped at word boundaries into the right column.
std::string twoColumns(const std::string& name, const std::string& description) {
    std::ostringstream out;
    std::string left = "  " + name;
    out << left;
    std::size_t column = left.size();
    if (column + 2 > kNameColumn) {
        out << "\n";
        column = 0;
    }
    std::istringstream words(description);
    std::string word;
    bool lineStarted = false;
    while (words >> word) {
        if (lineStarted && column + 1 + word.size() > kLineWidth) {
            out << "\n";
            column = 0;
            lineStarted = false;
        }
        if (!lineStarted) {
            out << std::string(kNameColumn - column, ' ');
            column = kNameColumn;
        } else {
            out << ' ';
            ++column;
        }
        out << word;
        column += word.size();
        lineStarted = true;
    }
    out << "\n";
    return out.str();
}

}  // namespace

std::string HelpFormatter::make_option_opts(const CLI::Option* option) const {
    if (option->get_expected_max() == 0) return "";  // a flag
    // Options name their value (N, PATH, a|b); CLI11's type names ("INT:INT in [1 - 100]") never show.
    return " " + (option->get_option_text().empty() ? std::string("VALUE") : option->get_option_text());
}

std::string HelpFormatter::make_option(const CLI::Option* option, bool positional) const {
    const std::string name = positional ? option->get_name(true, false) : option->get_name(false, true) + make_option_opts(option);
    return twoColumns(name, option->get_description());
}

std::string HelpFormatter::make_subcommand(const CLI::App* command) const {
    return twoColumns(command->get_name(), command->get_description());
}

}  // namespace eclair
