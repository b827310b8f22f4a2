#include "phonglab/app/cli/command_line.h"

#include <charconv>

#include "phonglab/headless/headless_renderer.h"

namespace phonglab::cli {
namespace {

bool is_option(const std::string& argument) {
    return argument.size() > 1 && argument[0] == '-';
}

// "--size=8x8" → "--size".
std::string option_name(const std::string& argument) {
    return argument.substr(0, argument.find('='));
}

std::string quoted(const std::string& command) {
    return "`" + command + "`";
}

// Who else has `option`, with how to write it: "`compare`'s (phonglab compare --heatmap)", or
// several joined by ", " and " or "; nullopt when no one has it.
std::optional<std::string> owners_of(const std::string& option, const CLI::App& cli,
                                     const std::vector<const CLI::App*>& commands, const CLI::App* except) {
    std::vector<std::string> owners;
    if (&cli != except && cli.get_option_no_throw(option))
        owners.push_back("the viewer's (phonglab " + option + ")");
    for (const CLI::App* command : commands)
        if (command != except && command->get_option_no_throw(option))
            owners.push_back(quoted(command->get_name()) + "'s (phonglab " + command->get_name() + " " +
                             option + ")");
    if (owners.empty()) return std::nullopt;
    std::string text = owners.front();
    for (std::size_t i = 1; i < owners.size(); ++i)
        text += (i + 1 == owners.size() ? " or " : ", ") + owners[i];
    return text;
}

std::string command_list(const std::vector<const CLI::App*>& commands) {
    std::string text;
    for (const CLI::App* command : commands) text += (text.empty() ? "" : ", ") + command->get_name();
    return text;
}

// An argument phonglab itself (the viewer) did not take: before a command, or with none.
std::string misplaced_before(const std::string& argument, const CLI::App& cli,
                             const std::vector<const CLI::App*>& commands, const CLI::App* used) {
    if (!is_option(argument))
        return "phonglab: " + quoted(argument) +
               " is not a command (the commands: " + command_list(commands) + ")";
    const std::string option = option_name(argument);
    if (used && used->get_option_no_throw(option))
        return "phonglab: " + option + " before " + quoted(used->get_name()) + " is " +
               quoted(used->get_name()) + "'s; put it after " + quoted(used->get_name());
    if (std::optional<std::string> owners = owners_of(option, cli, commands, &cli))
        return "phonglab: " + option + " is not the viewer's; it is " + *owners;
    return "phonglab: " + option + " is no option of phonglab's commands (phonglab --help lists them)";
}

// An argument `used` did not take.
std::string misplaced_after(const std::string& argument, const CLI::App& cli,
                            const std::vector<const CLI::App*>& commands, const CLI::App& used) {
    const std::string where = "phonglab " + used.get_name() + ": ";
    if (!is_option(argument))
        return where + "unexpected argument " + quoted(argument) + " (phonglab " + used.get_name() +
               " --help)";
    const std::string option = option_name(argument);
    if (std::optional<std::string> owners = owners_of(option, cli, commands, &used))
        return where + option + " is not " + quoted(used.get_name()) + "'s; it is " + *owners;
    return where + option + " is no option of phonglab's (phonglab " + used.get_name() + " --help lists " +
           quoted(used.get_name()) + "'s)";
}

}  // namespace

std::optional<std::pair<int, int>> parse_size(const std::string& text) {
    auto x = text.find('x');
    if (x == std::string::npos) return std::nullopt;
    int width = 0, height = 0;
    const char* end = text.data() + text.size();
    auto [w_end, w_error] = std::from_chars(text.data(), text.data() + x, width);
    auto [h_end, h_error] = std::from_chars(text.data() + x + 1, end, height);
    if (w_error != std::errc() || h_error != std::errc() || w_end != text.data() + x || h_end != end)
        return std::nullopt;
    if (width < 1 || height < 1 || width > 16384 || height > 16384) return std::nullopt;
    return std::pair{width, height};
}

std::string default_context_text() {
    const std::optional<HeadlessContext> built = default_context();
    return "PHONGLAB_CONTEXT, else " + (built ? context_name(*built) : std::string("none built"));
}

std::optional<std::string> misplaced_argument(const CLI::App& cli,
                                              const std::vector<const CLI::App*>& commands) {
    const CLI::App* used = nullptr;
    for (const CLI::App* command : commands)
        if (command->parsed()) used = command;
    if (used)
        for (const CLI::Option* option : cli.get_options())
            if (option->count() > 0) {
                const std::string name = option->get_name();
                std::string message =
                    "phonglab: " + name + " before " + quoted(used->get_name()) + " is the viewer's";
                if (used->get_option_no_throw(name))
                    return message + "; put it after " + quoted(used->get_name());
                return message + ", and " + quoted(used->get_name()) + " has no " + name;
            }
    // Before a command, the first argument no one took: an option, or a word that is no command.
    if (std::vector<std::string> before = cli.remaining(); !before.empty())
        return misplaced_before(before.front(), cli, commands, used);
    // After one, the first option out of place, else the first other argument (a value is named by
    // its option).
    auto first_of = [](const std::vector<std::string>& arguments) -> std::optional<std::string> {
        for (const std::string& argument : arguments)
            if (is_option(argument)) return argument;
        if (arguments.empty()) return std::nullopt;
        return arguments.front();
    };
    if (used)
        if (std::optional<std::string> argument = first_of(used->remaining()))
            return misplaced_after(*argument, cli, commands, *used);
    return std::nullopt;
}

}  // namespace phonglab::cli
