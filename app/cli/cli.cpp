#include "cli.hpp"

#include <CLI/CLI.hpp>
#include <map>
#include <memory>
#include <sstream>

#include "bushing/core/support/errors.hpp"
#include "command.hpp"

namespace bushing::cli {

namespace {

// Below every help text, in sections help2man turns into the man page's.
const char* const kFooter =
    "Directions:\n"
    "  D of --direction: x, y, z, rx, ry or rz, default x or the first direction in\n"
    "  the file. Units: translational directions mm, N, N/mm; rotational (rx, ry,\n"
    "  rz) deg, N*mm, N*mm/deg; s, Hz, loss angles in degrees; energies in N*mm.\n"
    "\n"
    "Measured files:\n"
    "  Columns are found by name (\"Axial Force [kN]\", \"Standardweg\") or, for a\n"
    "  name that says nothing, by unit; --columns time=NAME|N,displacement=...,\n"
    "  force=... names them (N: the column's number from 1; roles also frequency,\n"
    "  amplitude, stiffness, loss_angle, test), --header-line N the header row\n"
    "  (from 1), for every file of the command.\n"
    "\n"
    "CSV outputs:\n"
    "  Units in the header cells: time [s],displacement [mm],force [N] (rotational:\n"
    "  angle [deg], torque [N*mm]), no comment line; the summary beside the file,\n"
    "  on stderr when the CSV goes to stdout.\n"
    "\n"
    "Exit status:\n"
    "  0 ok, 1 check found errors, 2 bad input (named on stderr).\n";

const char* const kDescription =
    "Rubber-bushing models for MSC Adams from the command line: the design file, its "
    "checks and calibration, loops, sweeps and run-in, comparison with measured data and "
    "fits, the Adams exports and the datasheet.";

std::vector<CommandSpec> allCommands() {
    std::vector<CommandSpec> all;
    for (auto group : {designCommands, simulationCommands, exportCommands, measuredCommands,
                       synthesizeCommands, datasheetCommands})
        for (CommandSpec& c : group()) all.push_back(std::move(c));
    return all;
}

// "--amplitude X0", "[--routine R]".
std::string optionUsage(const OptionSpec& o) {
    const std::string s = "--" + o.name + (o.value.empty() ? "" : " " + o.value);
    return o.required ? s : "[" + s + "]";
}

// Every help line ends before column kLineWidth; a command's option table puts the
// options' help at kOptionColumn.
constexpr std::size_t kLineWidth = 79;
constexpr std::size_t kOptionColumn = 30;
constexpr std::size_t kOptionHelpWidth = kLineWidth - kOptionColumn;

// The command's usage, generated from its rows: name, arguments and options after `lead`
// ("Usage: bushing-cli "), lines broken before kLineWidth, the later ones indented by
// `indent`.
std::string synopsis(const std::string& lead, const CommandSpec& c, std::size_t indent) {
    std::vector<std::string> words;
    if (!c.arguments.empty()) words.push_back(c.arguments);
    for (const OptionSpec& o : c.options) words.push_back(optionUsage(o));
    std::string text, line = lead + c.name;
    for (const std::string& w : words) {
        if (line.size() + 1 + w.size() > kLineWidth) {
            text += line + "\n";
            line = std::string(indent, ' ') + w;
        } else {
            line += " " + w;
        }
    }
    return text + line + "\n";
}

// `text` refilled into lines of at most `width` characters, each indented by `by`, without
// a newline at the end (the rows' help is written as one paragraph; its line breaks are
// not kept).
std::string wrapped(const std::string& text, std::size_t width, std::size_t by = 0) {
    std::istringstream words(text);
    std::string out, line, w;
    while (words >> w) {
        if (!line.empty() && line.size() + 1 + w.size() > width) {
            out += std::string(by, ' ') + line + "\n";
            line.clear();
        }
        line += (line.empty() ? "" : " ") + w;
    }
    out += line.empty() ? "" : std::string(by, ' ') + line;
    if (!out.empty() && out.back() == '\n') out.pop_back();
    return out;
}

// Runs of blank lines as one (CLI11's sections begin with one of their own).
std::string oneBlankLine(std::string s) {
    for (auto p = s.find("\n\n\n"); p != std::string::npos; p = s.find("\n\n\n")) s.erase(p, 1);
    return s;
}

// The help texts: `bushing-cli --help` lists every command with its usage, in the layout
// help2man reads (Usage:, the description, sections, Options:); `CMD --help` is the
// command's usage, what it does and CLI11's table of its arguments and options.
class HelpFormatter : public CLI::Formatter {
  public:
    explicit HelpFormatter(const std::vector<CommandSpec>& commands) : commands_(commands) {
        column_width(kOptionColumn);
        label("Positionals", "Arguments");
    }

    std::string make_help(const CLI::App* app, std::string name,
                          CLI::AppFormatMode mode) const override {
        if (app->get_parent() == nullptr) return topHelp(app, mode);
        for (const CommandSpec& c : commands_)
            if (c.name == app->get_name()) {
                std::ostringstream out;
                out << synopsis("Usage: bushing-cli ", c, 8) << "\n"
                    << wrapped(c.help, kLineWidth) << "\n\n"
                    << make_positionals(app) << make_groups(app, mode) << "\n"
                    << kFooter;
                return oneBlankLine(out.str());
            }
        return CLI::Formatter::make_help(app, name, mode);
    }

    std::string topHelp(const CLI::App* app, CLI::AppFormatMode mode) const {
        std::ostringstream out;
        out << "Usage: bushing-cli COMMAND [ARGUMENTS] [OPTIONS]\n"
            << "  or:  bushing-cli COMMAND --help\n"
            << "  or:  bushing-cli help COMMAND\n"
            << "  or:  bushing-cli --version\n"
            << wrapped(kDescription, kLineWidth) << "\n\nCommands:\n";
        for (const CommandSpec& c : commands_)
            out << synopsis("  ", c, 2) << wrapped(c.help, kLineWidth - 10, 10) << "\n";
        out << make_groups(app, mode) << "\n" << kFooter;
        return out.str();
    }

  private:
    const std::vector<CommandSpec>& commands_;
};

// What CLI11 parsed for one command's rows: positionals, option values and flags.
struct Parsed {
    std::vector<std::string> positional;
    std::map<std::string, std::string> values;
};

// The parser of every command, built from the rows; `parsed` holds what it reads.
std::unique_ptr<CLI::App> makeParser(const std::vector<CommandSpec>& commands,
                                     std::map<std::string, Parsed>& parsed,
                                     std::shared_ptr<HelpFormatter> help) {
    auto app = std::make_unique<CLI::App>(kDescription, "bushing-cli");
    app->formatter(help);
    app->set_help_flag("-h,--help", "print this help and exit");
    app->add_flag("--version")->description("print the version and exit");
    for (const CommandSpec& c : commands) {
        CLI::App* sub = app->add_subcommand(c.name, c.help);
        sub->formatter(help);
        sub->set_help_flag("-h,--help", "print this help and exit");
        sub->allow_extras();  // unknown options are named by run(), as the command's
        Parsed& p = parsed[c.name];
        // every positional argument in order; the command checks their count
        const std::string arguments = c.arguments.empty() ? "ARGUMENTS" : c.arguments;
        const auto space = arguments.find(' ');
        CLI::Option* args = sub->add_option(arguments.substr(0, space), p.positional,
                                            wrapped(c.argumentsHelp, kOptionHelpWidth));
        args->option_text(space == std::string::npos ? " " : arguments.substr(space + 1));
        if (c.arguments.empty()) args->group("");  // none: not in the help
        for (const OptionSpec& o : c.options) {
            if (o.isFlag()) {
                CLI::Option* f =
                    sub->add_flag("--" + o.name)->description(wrapped(o.help, kOptionHelpWidth));
                if (!o.value.empty()) f->option_text(o.value);
            } else {
                sub->add_option("--" + o.name, p.values[o.name], wrapped(o.help, kOptionHelpWidth))
                    ->type_name(o.value)
                    ->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
            }
        }
    }
    return app;
}

// The arguments CLI11 read for `c`; UsageError for an option it does not know or one given
// twice, with the messages of the hand-written parser before it.
Args argsOf(const CommandSpec& c, const CLI::App& sub, const Parsed& p) {
    Args a;
    a.command = c.name;
    a.positional = p.positional;
    for (const std::string& extra : sub.remaining())
        throw UsageError("unknown option '" + extra + "' for '" + c.name + "'");
    for (const OptionSpec& o : c.options) {
        const CLI::Option* opt = sub.get_option("--" + o.name);
        if (opt->count() == 0) continue;
        if (o.isFlag()) {
            a.flags[o.name] = true;
            continue;
        }
        if (opt->count() > 1) throw UsageError("--" + o.name + " given twice");
        a.options[o.name] = p.values.at(o.name);
    }
    return a;
}

std::string commandNames(const std::vector<CommandSpec>& commands) {
    std::string s;
    for (std::size_t i = 0; i < commands.size(); ++i)
        s += (i == 0 ? "" : i + 1 == commands.size() ? " or " : ", ") + commands[i].name;
    return s;
}

}  // namespace

int run(const std::vector<std::string>& argv, std::ostream& out, std::ostream& err) {
    try {
        const std::vector<CommandSpec> commands = allCommands();
        std::map<std::string, Parsed> parsed;
        std::unique_ptr<CLI::App> app =
            makeParser(commands, parsed, std::make_shared<HelpFormatter>(commands));
        if (argv.empty()) {
            err << app->help();
            return 2;
        }
        const auto find = [&](const std::string& name) -> const CommandSpec* {
            for (const CommandSpec& c : commands)
                if (c.name == name) return &c;
            return nullptr;
        };
        const auto unknown = [&](const std::string& name) {
            return UsageError("unknown command '" + name + "' (expected " + commandNames(commands) +
                              ")");
        };
        // help COMMAND: the command's help, as COMMAND --help
        if (argv[0] == "help") {
            if (argv.size() == 1) {
                out << app->help();
                return 0;
            }
            if (!find(argv[1])) throw unknown(argv[1]);
            out << app->get_subcommand(argv[1])->help();
            return 0;
        }
        const bool topOption = argv[0] == "-h" || argv[0] == "--help" || argv[0] == "--version";
        if (!topOption && !find(argv[0])) throw unknown(argv[0]);
        try {
            std::vector<std::string> reversed(argv.rbegin(), argv.rend());  // CLI11's order
            app->parse(reversed);
        } catch (const CLI::CallForHelp&) {
            out << app->help();  // the chosen command's, else every command's
            return 0;
        } catch (const CLI::ParseError& e) {
            throw UsageError(e.what());
        }
        if (app->get_option("--version")->count() > 0) {
            out << "bushing-cli " << BUSHING_VERSION << "\n";
            return 0;
        }
        for (const CommandSpec& c : commands) {
            const CLI::App* sub = app->get_subcommand(c.name);
            if (sub->parsed()) return c.run(argsOf(c, *sub, parsed.at(c.name)), out, err);
        }
        throw UsageError("missing COMMAND (expected " + commandNames(commands) + ")");
    } catch (const UsageError& e) {
        err << "bushing-cli: " << e.what() << "\n"
            << "run 'bushing-cli --help' for usage\n";
        return 2;
    } catch (const core::InputError& e) {
        err << "bushing-cli: " << e.what() << "\n";
        return 2;
    } catch (const std::exception& e) {
        err << "bushing-cli: " << e.what() << "\n";
        return 2;
    }
}

}  // namespace bushing::cli
