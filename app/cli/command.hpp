#pragma once
// A bushing-cli subcommand as data: its arguments and options, declared once. cli.cpp builds
// the CLI11 parser and every help text from these rows; the command reads what was given
// from Args and checks the values itself, so its messages name the option and the value.
#include <map>
#include <optional>
#include <ostream>
#include <stdexcept>
#include <string>
#include <vector>

namespace bushing::cli {

// A usage error: exit 2, "run 'bushing-cli --help' for usage" after the message.
struct UsageError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// What the command line gave one subcommand: the positional arguments in order, the value
// of each option given (by name, without "--") and the flags given.
struct Args {
    std::string command;
    std::vector<std::string> positional;
    std::map<std::string, std::string> options;
    std::map<std::string, bool> flags;

    bool flag(const std::string& f) const { return flags.count(f) > 0; }
    std::optional<std::string> opt(const std::string& k) const;
    // --k as a finite number (`positive`: > 0); `def` when not given, else "missing --k".
    double number(const std::string& k, std::optional<double> def, bool positive = true) const;
    // --k as a whole number in lo..hi; `def` when not given.
    int integer(const std::string& k, int def, int lo, int hi) const;
};

// One option of a subcommand.
struct OptionSpec {
    std::string name;       // without "--": "amplitude"
    std::string value;      // the value's name in the usage ("X0"); empty: a flag
    std::string help;       // what it does, its unit and default; lines broken with '\n'
    bool required = false;  // shown without brackets (the command checks it, with its message)
    bool flag = false;      // a flag that shows `value` after it (--measured FILE...)

    bool isFlag() const { return flag || value.empty(); }
};

using Handler = int (*)(const Args&, std::ostream& out, std::ostream& err);

struct CommandSpec {
    std::string name;       // "loop"
    std::string arguments;  // the positional arguments as the usage shows them: "DESIGN"
    std::string argumentsHelp;
    std::string help;  // what the command does (lines broken with '\n')
    std::vector<OptionSpec> options;
    Handler run = nullptr;
};

// The options several commands share, with one wording.
OptionSpec directionOption();
OptionSpec routineOption();
OptionSpec jsonOption();
OptionSpec columnsOption();
OptionSpec headerLineOption();

// The commands by group, in the order the help lists them.
std::vector<CommandSpec> designCommands();      // new, check, calibrate, compare-routines
std::vector<CommandSpec> simulationCommands();  // loop, sweep, simulate, runin
std::vector<CommandSpec> exportCommands();      // export
std::vector<CommandSpec> measuredCommands();    // compare, fit
std::vector<CommandSpec> synthesizeCommands();  // synthesize
std::vector<CommandSpec> datasheetCommands();   // datasheet

}  // namespace bushing::cli
