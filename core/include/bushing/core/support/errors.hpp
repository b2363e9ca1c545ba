#pragma once
// Errors from reading user files and arguments: they say what is wrong and where.
#include <stdexcept>
#include <string>

namespace bushing::core {

struct InputError : std::runtime_error {
    InputError(std::string file, int line, int column, std::string key, const std::string& message);
    std::string file;    // may be empty
    int line = 0;        // 1-based, 0 if not applicable
    int column = 0;      // 1-based, 0 if not applicable
    std::string key;     // key path or column name, may be empty
    std::string detail;  // the message without location
};

}  // namespace bushing::core
