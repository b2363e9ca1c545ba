#pragma once
// Transparent huge pages for the importer's file-long buffers (internal).
#include <cstddef>
#include <cstdint>
#include <vector>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace bushing::core::detail {

// Asks the kernel to back the whole 2 MiB pages inside [p, p + bytes) with transparent huge
// pages (Linux; effective in the THP modes "madvise" and "always"). A fresh 8 MB column
// filled through 4 KiB pages takes 2,048 page faults, which on a virtual machine cost
// several microseconds each: measured, three such columns filled in 32 ms through small
// pages and 8 ms through huge ones. Only a hint: the contents stay, and where it is not
// taken (another OS, THP off) nothing changes.
inline void adviseHugePages([[maybe_unused]] void* p, [[maybe_unused]] std::size_t bytes) {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    constexpr std::uintptr_t kHuge = std::uintptr_t{2} << 20;
    if (bytes < 2 * kHuge) return;
    const auto at = reinterpret_cast<std::uintptr_t>(p);
    const std::uintptr_t begin = (at + kHuge - 1) & ~(kHuge - 1), end = (at + bytes) & ~(kHuge - 1);
    if (end > begin) madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
#endif
}

// v.reserve(n), the storage advised for huge pages.
template <class T>
void reserveOnHugePages(std::vector<T>& v, std::size_t n) {
    v.reserve(n);
    adviseHugePages(v.data(), v.capacity() * sizeof(T));
}

}  // namespace bushing::core::detail
