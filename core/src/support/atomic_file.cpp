#include "bushing/core/support/atomic_file.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>

#include "bushing/core/support/errors.hpp"
#include "csv_tokenizer.hpp"
#include "huge_pages.hpp"

namespace bushing::core {

namespace fs = std::filesystem;

void writeFileAtomically(const std::string& path, const std::string& content) {
    const fs::path target(path);
    std::error_code ec;
    if (fs::is_directory(target, ec))
        throw InputError(path, 0, 0, "", "is a directory, not a file");
    const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
    std::random_device rd;
    const fs::path tmp = dir / ("." + target.filename().string() + ".tmp" + std::to_string(rd()));
    FILE* f = std::fopen(tmp.c_str(), "wb");
    if (!f) throw InputError(path, 0, 0, "", std::string("cannot write: ") + std::strerror(errno));
    const bool wrote = std::fwrite(content.data(), 1, content.size(), f) == content.size();
    const bool flushed = std::fflush(f) == 0 && ::fsync(::fileno(f)) == 0;
    const bool closed = std::fclose(f) == 0;
    if (!(wrote && flushed && closed)) {
        const int e = errno;
        fs::remove(tmp, ec);
        throw InputError(path, 0, 0, "",
                         std::string("writing failed, previous file kept: ") + std::strerror(e));
    }
    // keep the permissions of an existing file
    struct stat st {};
    if (::stat(path.c_str(), &st) == 0) ::chmod(tmp.c_str(), st.st_mode & 07777);
    if (std::rename(tmp.c_str(), path.c_str()) != 0) {
        const int e = errno;
        fs::remove(tmp, ec);
        throw InputError(
            path, 0, 0, "",
            std::string("cannot replace the file, previous file kept: ") + std::strerror(e));
    }
}

std::string readTextFile(const std::string& path, std::size_t maxBytes) {
    std::error_code ec;
    const fs::path p(path);
    if (!fs::exists(p, ec)) throw InputError(path, 0, 0, "", "no such file");
    if (fs::is_directory(p, ec)) throw InputError(path, 0, 0, "", "is a directory, not a file");
    const auto size = fs::file_size(p, ec);
    if (!ec && size > maxBytes)
        throw InputError(path, 0, 0, "",
                         "file is " + std::to_string(size) + " bytes, more than the " +
                             std::to_string(maxBytes) + " this reader accepts");
    std::ifstream in(p, std::ios::binary);
    if (!in) throw InputError(path, 0, 0, "", std::string("cannot read: ") + std::strerror(errno));
    // One block of the size the file system gives (a 10^6-row file through a string stream
    // was copied twice more), then whatever a file that grew meanwhile, or one without a
    // size, still holds.
    std::string s;
    if (!ec) {
        // the buffer on huge pages before its first touch (a 24 MB file: 6,000 page faults
        // fewer; huge_pages.hpp)
        s.reserve(static_cast<std::size_t>(size));
        detail::adviseHugePages(s.data(), s.capacity());
        s.resize(static_cast<std::size_t>(size));
    }
    in.read(s.data(), static_cast<std::streamsize>(s.size()));
    s.resize(static_cast<std::size_t>(in.gcount()));
    char block[1 << 16];
    while (in && in.read(block, sizeof block).gcount() > 0)
        s.append(block, static_cast<std::size_t>(in.gcount()));
    if (in.bad()) throw InputError(path, 0, 0, "", "read error");
    detail::checkTextEncoding(s, path);  // UTF-16/32 ("save as UTF-8"), NUL bytes (the line)
    return s;
}

}  // namespace bushing::core
