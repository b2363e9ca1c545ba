#pragma once
// bushing-cli: the command-line tool on the core. Exit codes: 0 success, 1 check found
// errors, 2 bad input (file, key, line or argument named on stderr).
#include <ostream>
#include <string>
#include <vector>

namespace bushing::cli {

// `args` without the program name (argv[1..]).
int run(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

}  // namespace bushing::cli
