// The win64 FIESUB library (bushing_fiesub.dll) against the Linux library: loads the DLL
// with LoadLibrary, as Adams on Windows loads a user library, replays the calls of a cases
// file that tests/adams/fiesub_wine_cases.cpp wrote by driving libbushing_fiesub.so, and
// compares each result with the Linux library's. Runs under Wine in ctest
// (tests/adams/windows/run_wine_harness.sh).
//   fiesub_wine_harness.exe bushing_fiesub.dll cases.txt
// Exit status 0: every case within the tolerance; 1: a deviation or a missing entry point;
// 2: the files cannot be read.
//
// Cases file (text, numbers with 17 significant digits, "nan" for NaN):
//   bushing-fiesub-cases 1 TOLERANCE
//   array ID N v1 .. vN                     an ARRAY/ID this program serves through c_gtaray
//   case ID DIRECTION ENTRY NPAR NCALLS LABEL   ENTRY: c (Fiesub), f (fiesub_) or F
//                                           (FIESUB); LABEL: the model, one word
//   p1 .. pNPAR
//   t x v dflag iflag F dFdx dFdv           NCALLS lines: the call (x, v in component
//                                           DIRECTION) and the Linux library's field and
//                                           diagonal partials (0 when dflag is 0)
// A case whose outputs are NaN is a par-list the library refuses: the DLL must return NaN
// and report an error (bushing_fiesub_last_error).
#include <windows.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "fiesub.h"

namespace {

std::map<int, std::vector<double>>& arrays() {
    static std::map<int, std::vector<double>> a;
    return a;
}

}  // namespace

// The Adams utility c_gtaray as the solver exports it: the DLL finds it in this executable's
// export table (adams/adams_utilities.cpp), as it finds the solver's inside Adams.
extern "C" __declspec(dllexport) void c_gtaray(int id, double* array, int* number, int* istat) {
    const auto it = arrays().find(id);
    if (it == arrays().end()) {
        *number = 0;
        *istat = 1;
        return;
    }
    std::copy(it->second.begin(), it->second.end(), array);
    *number = static_cast<int>(it->second.size());
    *istat = 0;
}

namespace {

using FiesubC = void (*)(const sAdamsField*, double, double*, double*, int, int, double*, double*,
                         double*);
using FiesubF = void (*)(const int*, const double*, const double*, const int*, const double*,
                         const double*, const int*, const int*, double*, double*, double*);
using LastErrorFn = const char* (*)(int);
using ResetFn = void (*)();

template <class F>
F entry(HMODULE lib, const char* name) {
    F f = nullptr;
    if (FARPROC p = GetProcAddress(lib, name)) std::memcpy(&f, &p, sizeof(f));
    if (!f) std::fprintf(stderr, "FAIL: the DLL does not export %s\n", name);
    return f;
}

double number(const std::string& token) {
    return std::strtod(token.c_str(), nullptr);  // reads "nan" and every 17-digit number
}

// |a - b| relative to the case's peak; NaN equals NaN only.
double deviation(double a, double b, double peak) {
    if (std::isnan(a) || std::isnan(b)) return std::isnan(a) && std::isnan(b) ? 0.0 : INFINITY;
    return std::abs(a - b) / (peak > 0.0 ? peak : 1.0);
}

struct Call {
    double t, x, v;
    int dflag, iflag;
    double force, dfdx, dfdv;
};

}  // namespace

int main(int argc, char** argv) {
    if (argc != 3) {
        std::fprintf(stderr, "usage: %s bushing_fiesub.dll cases.txt\n", argv[0]);
        return 2;
    }
    HMODULE lib = LoadLibraryA(argv[1]);
    if (!lib) {
        std::fprintf(stderr, "FAIL: LoadLibrary(%s): error %lu\n", argv[1], GetLastError());
        return 1;
    }
    const auto fiesubC = entry<FiesubC>(lib, "Fiesub");
    const auto fiesubLower = entry<FiesubF>(lib, "fiesub_");
    const auto fiesubUpper = entry<FiesubF>(lib, "FIESUB");
    const auto lastError = entry<LastErrorFn>(lib, "bushing_fiesub_last_error");
    const auto reset = entry<ResetFn>(lib, "bushing_fiesub_reset");
    if (!fiesubC || !fiesubLower || !fiesubUpper || !lastError || !reset) return 1;

    std::ifstream in(argv[2]);
    std::string magic, token;
    int format = 0;
    double tolerance = 0.0;
    if (!(in >> magic >> format >> token) || magic != "bushing-fiesub-cases" || format != 1) {
        std::fprintf(stderr, "FAIL: %s is not a cases file of format 1\n", argv[2]);
        return 2;
    }
    tolerance = number(token);
    int cases = 0, failed = 0;
    long calls = 0;
    double worstAll = 0.0;
    std::string kind;
    while (in >> kind) {
        if (kind == "array") {
            int id = 0, n = 0;
            in >> id >> n;
            std::vector<double>& a = arrays()[id];
            for (int i = 0; i < n && in >> token; ++i) a.push_back(number(token));
            continue;
        }
        if (kind != "case") {
            std::fprintf(stderr, "FAIL: unexpected '%s' in %s\n", kind.c_str(), argv[2]);
            return 2;
        }
        int id = 0, dir = 0, npar = 0, ncalls = 0;
        std::string which, label;
        in >> id >> dir >> which >> npar >> ncalls >> label;
        if (!in || dir < 0 || dir > 5 || npar < 0 || ncalls < 0) {
            std::fprintf(stderr, "FAIL: bad case header in %s\n", argv[2]);
            return 2;
        }
        std::vector<double> par(static_cast<std::size_t>(npar));
        for (double& p : par) {
            in >> token;
            p = number(token);
        }
        std::vector<Call> cs(static_cast<std::size_t>(ncalls));
        double peakF = 0.0, peakK = 0.0, peakC = 0.0;
        bool refused = false;
        for (Call& c : cs) {
            std::string f[8];
            for (std::string& s : f) in >> s;
            c = {number(f[0]),
                 number(f[1]),
                 number(f[2]),
                 std::atoi(f[3].c_str()),
                 std::atoi(f[4].c_str()),
                 number(f[5]),
                 number(f[6]),
                 number(f[7])};
            refused = refused || std::isnan(c.force);
            if (!std::isnan(c.force)) peakF = std::max(peakF, std::abs(c.force));
            if (!std::isnan(c.dfdx)) peakK = std::max(peakK, std::abs(c.dfdx));
            if (!std::isnan(c.dfdv)) peakC = std::max(peakC, std::abs(c.dfdv));
        }
        if (!in) {
            std::fprintf(stderr, "FAIL: %s ends inside case %d\n", argv[2], id);
            return 2;
        }
        const sAdamsField fie{id, npar, par.data(), 1, 2};
        double worst = 0.0;
        bool others = true;  // every other component and partial zero
        for (const Call& c : cs) {
            double disp[6] = {}, velo[6] = {}, field[6], dfd[36] = {}, dfv[36] = {};
            disp[dir] = c.x;
            velo[dir] = c.v;
            if (which == "c") {
                fiesubC(&fie, c.t, disp, velo, c.dflag, c.iflag, field, dfd, dfv);
            } else {
                const FiesubF f = which == "F" ? fiesubUpper : fiesubLower;
                f(&id, &c.t, par.data(), &npar, disp, velo, &c.dflag, &c.iflag, field, dfd, dfv);
            }
            const int d = dir * 7;  // the diagonal entry of the 6x6 column-major partials
            worst = std::max({worst, deviation(field[dir], c.force, peakF),
                              c.dflag ? deviation(dfd[d], c.dfdx, peakK) : 0.0,
                              c.dflag ? deviation(dfv[d], c.dfdv, peakC) : 0.0});
            for (int i = 0; i < 6; ++i)
                if (i != dir && !refused && field[i] != 0.0) others = false;
            if (c.dflag && !refused)
                for (int i = 0; i < 36; ++i)
                    if (i != d && (dfd[i] != 0.0 || dfv[i] != 0.0)) others = false;
        }
        const bool reported = std::strlen(lastError(id)) > 0;
        const bool ok = worst <= tolerance && others && reported == refused;
        std::printf(
            "case %d %s (direction %d, entry %s, %d calls%s): worst deviation %.3g of "
            "peak%s%s\n",
            id, label.c_str(), dir, which.c_str(), ncalls, refused ? ", refused par-list" : "",
            worst, others ? "" : "; another component or partial is not zero",
            reported == refused ? ""
            : refused           ? "; no error reported"
                                : "; an error reported");
        if (refused && reported) std::printf("  error: %s\n", lastError(id));
        worstAll = std::max(worstAll, worst);
        calls += ncalls;
        ++cases;
        failed += ok ? 0 : 1;
    }
    reset();
    std::printf(
        "%d cases, %ld calls: worst deviation from the Linux library %.3g of peak "
        "(tolerance %.3g); %d failed\n",
        cases, calls, worstAll, tolerance, failed);
    if (cases == 0) {
        std::fprintf(stderr, "FAIL: no case in %s\n", argv[2]);
        return 2;
    }
    return failed == 0 ? 0 : 1;
}
