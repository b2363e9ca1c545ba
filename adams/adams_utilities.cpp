#include "adams_utilities.hpp"

#if defined(_WIN32)
#include <windows.h>
// after windows.h: K32EnumProcessModules is kernel32's (Windows 7 and later)
#include <psapi.h>

#include <cstring>
#include <vector>
#else
// Default visibility, so that they bind at load time to the solver's.
#define ADAMS_UTILITY extern "C" __attribute__((weak, visibility("default")))
ADAMS_UTILITY void c_errmes(int errflg, const char* mesage, int id, const char* endflg);
ADAMS_UTILITY void c_usrmes(int msgflg, const char* mesage, int id, const char* msgtyp);
ADAMS_UTILITY void c_adams_serialize_integers(const int* data, int count);
ADAMS_UTILITY void c_adams_unserialize_integers(int* data, int count);
ADAMS_UTILITY void c_adams_serialize_doubles(const double* data, int count);
ADAMS_UTILITY void c_adams_unserialize_doubles(double* data, int count);
ADAMS_UTILITY void c_gtaray(int id, double* array, int* number, int* istat);
ADAMS_UTILITY void c_akispl(double xval, double zval, int id, int iord, double* array, int* errflg);
#endif

namespace bushing::adams {

namespace {

#if defined(_WIN32)
// The modules loaded in this process, the executable first.
std::vector<HMODULE> processModules() {
    std::vector<HMODULE> modules(256);
    for (;;) {
        DWORD needed = 0;
        const DWORD bytes = static_cast<DWORD>(modules.size() * sizeof(HMODULE));
        if (!K32EnumProcessModules(GetCurrentProcess(), modules.data(), bytes, &needed))
            return {GetModuleHandleW(nullptr)};
        if (needed <= bytes) {
            modules.resize(needed / sizeof(HMODULE));
            return modules;
        }
        modules.resize(needed / sizeof(HMODULE) + 16);
    }
}

template <class F>
void lookUp(const std::vector<HMODULE>& modules, const char* name, F& entry) {
    entry = nullptr;
    for (HMODULE m : modules)
        if (FARPROC p = GetProcAddress(m, name)) {
            // a function pointer to a function pointer of the utility's own type
            static_assert(sizeof(p) == sizeof(entry));
            std::memcpy(&entry, &p, sizeof(entry));
            return;
        }
}

AdamsUtilities find() {
    const std::vector<HMODULE> modules = processModules();
    AdamsUtilities u{};
    lookUp(modules, "c_errmes", u.errmes);
    lookUp(modules, "c_usrmes", u.usrmes);
    lookUp(modules, "c_adams_serialize_integers", u.serializeIntegers);
    lookUp(modules, "c_adams_unserialize_integers", u.unserializeIntegers);
    lookUp(modules, "c_adams_serialize_doubles", u.serializeDoubles);
    lookUp(modules, "c_adams_unserialize_doubles", u.unserializeDoubles);
    lookUp(modules, "c_gtaray", u.gtaray);
    lookUp(modules, "c_akispl", u.akispl);
    return u;
}
#else
AdamsUtilities find() {
    return {&c_errmes,
            &c_usrmes,
            &c_adams_serialize_integers,
            &c_adams_unserialize_integers,
            &c_adams_serialize_doubles,
            &c_adams_unserialize_doubles,
            &c_gtaray,
            &c_akispl};
}
#endif

}  // namespace

const AdamsUtilities& adamsUtilities() {
    static const AdamsUtilities utilities = find();
    return utilities;
}

}  // namespace bushing::adams
