// bushing-cli: command-line front end of the core (commands in cli.hpp).
#include <iostream>
#include <string>
#include <vector>

#include "cli.hpp"

int main(int argc, char** argv) {
    std::vector<std::string> args(argv + 1, argv + argc);
    return bushing::cli::run(args, std::cout, std::cerr);
}
