#pragma once
#include <string>

namespace bushing::core {

// Writes `content` to a temporary file in the target's folder, flushes it and renames
// it over `path`. On any failure the temporary is removed, `path` is untouched and an
// InputError says why.
void writeFileAtomically(const std::string& path, const std::string& content);
// Reads a whole text file; InputError if missing, a directory, unreadable, binary
// (NUL bytes: the line of the first), UTF-16/32 (save as UTF-8) or larger than maxBytes.
std::string readTextFile(const std::string& path, std::size_t maxBytes = 256u << 20);

}  // namespace bushing::core
