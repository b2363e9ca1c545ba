// Writes the cases the win64 FIESUB library is checked with under Wine
// (tests/adams/windows/fiesub_wine_harness.cpp, which documents the file): every model the
// library runs, driven through the Linux library (libbushing_fiesub.so, dlopen) as a
// solver drives it, the Linux results stored with 17 digits.
//   fiesub_wine_cases OUT.txt TOLERANCE
// Histories: a sine about a 1 mm preload with a second tone, variable steps from 1e-5 to
// 1e-2 s, corrector trials with the Jacobian, dependency passes (iflag 1), steps tried and
// rejected; per case one of the three entry points. Besides: a par-list held in an ARRAY
// (USER(0, id): the DLL reads it through c_gtaray, which the harness exports), the units
// m-N-s, a rotational direction, and a par-list the library refuses (NaN and an error).
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "adams_test_support.hpp"
#include "bushing/core/design/calibration.hpp"
#include "bushing/core/export/adams.hpp"
#include "bushing/core/support/units.hpp"
#include "fiesub.h"

using namespace bushing::core;

namespace {

struct Call {
    double t, x, v;
    int dflag, iflag;
};

std::vector<Call> solverCalls(unsigned seed, int steps, double scale) {
    std::mt19937 g(seed);
    std::uniform_real_distribution<double> u01(0.0, 1.0);
    const double f1 = 1.0 + 9.0 * u01(g), f2 = 20.0 + 60.0 * u01(g);
    auto x = [&](double t) {
        return scale *
               (1.0 + 0.8 * std::sin(2.0 * kPi * f1 * t) + 0.1 * std::sin(2.0 * kPi * f2 * t));
    };
    auto v = [&](double t) {
        return scale * (0.8 * 2.0 * kPi * f1 * std::cos(2.0 * kPi * f1 * t) +
                        0.1 * 2.0 * kPi * f2 * std::cos(2.0 * kPi * f2 * t));
    };
    std::vector<Call> c;
    double t = 0.0;
    c.push_back({t, x(t), v(t), 0, 1});  // set-up pass
    c.push_back({t, x(t), v(t), 1, 0});
    for (int k = 0; k < steps; ++k) {
        const double h = 1e-5 * std::pow(10.0, 3.0 * u01(g));
        if (u01(g) < 0.1)
            c.push_back({t + 3.0 * h, x(t + 3.0 * h) + 0.2 * scale * u01(g), 0.0, 1, 0});
        const double tn = t + h;
        c.push_back({tn, x(tn) + 1e-3 * scale * u01(g), v(tn), 1, 0});
        c.push_back({tn, x(tn) + 1e-5 * scale * u01(g), v(tn), 0, 0});
        if (k % 7 == 0) c.push_back({tn, 50.0 * scale * u01(g), 0.0, 0, 1});
        c.push_back({tn, x(tn), v(tn), 1, 0});
        t = tn;
    }
    return c;
}

struct Case {
    int id;
    int direction;
    std::string label;          // the model, as the harness prints it
    char entry;                 // c: Fiesub, f: fiesub_, F: FIESUB
    std::vector<double> par;    // what the FIELD passes
    std::vector<double> array;  // the ARRAY's values when par is USER(0, id)
    std::vector<Call> calls;
};

void write(std::FILE* out, const Case& k, test::FiesubLibrary& lib) {
    // the Linux reference: the par-list itself (an ARRAY case runs on the ARRAY's values,
    // which the library would read through c_gtaray)
    const std::vector<double>& par = k.array.empty() ? k.par : k.array;
    const int npar = static_cast<int>(par.size());
    if (!k.array.empty()) {
        std::fprintf(out, "array %d %zu", static_cast<int>(k.par[1]), k.array.size());
        for (double a : k.array) std::fprintf(out, " %.17g", a);
        std::fprintf(out, "\n");
    }
    std::fprintf(out, "case %d %d %c %zu %zu %s\n", k.id, k.direction, k.entry, k.par.size(),
                 k.calls.size(), k.label.c_str());
    for (std::size_t i = 0; i < k.par.size(); ++i)
        std::fprintf(out, "%s%.17g", i ? " " : "", k.par[i]);
    std::fprintf(out, "\n");
    for (const Call& c : k.calls) {
        double disp[6] = {}, velo[6] = {}, field[6], dfd[36] = {}, dfv[36] = {};
        disp[k.direction] = c.x;
        velo[k.direction] = c.v;
        lib.f(&k.id, &c.t, par.data(), &npar, disp, velo, &c.dflag, &c.iflag, field, dfd, dfv);
        const int d = k.direction * 7;
        std::fprintf(out, "%.17g %.17g %.17g %d %d %.17g %.17g %.17g\n", c.t, c.x, c.v, c.dflag,
                     c.iflag, field[k.direction], c.dflag ? dfd[d] : 0.0, c.dflag ? dfv[d] : 0.0);
    }
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 3) {
        std::fprintf(stderr, "usage: %s OUT.txt TOLERANCE\n", argv[0]);
        return 2;
    }
    test::FiesubLibrary& lib = test::fiesubLibrary();
    if (!lib.handle || !lib.f) {
        std::fprintf(stderr, "cannot load %s: %s\n", BUSHING_FIESUB_PATH, dlerror());
        return 1;
    }
    std::vector<DirectionDesign> kinds;
    for (Routine r : allRoutines()) {
        DirectionDesign d = defaultDesign().directions.at(Direction::X);
        d.routine = r;
        kinds.push_back(d);
    }
    DirectionDesign lin = kinds.front(), hydro = kinds.front();
    lin.type = BushingType::Linear;
    lin.linear.cNsPerMm = 1.5;
    hydro.type = BushingType::Hydro;
    kinds.push_back(lin);
    kinds.push_back(hydro);

    std::vector<Case> cases;
    const char entries[3] = {'c', 'f', 'F'};
    int id = 100;
    for (const DirectionDesign& d : kinds) {
        const int dir = id % 3;  // x, y, z in turn
        const auto par =
            encodeParList(calibrate(d).parameters, d.routine,
                          kAllDirections[static_cast<std::size_t>(dir)], UnitSystem::MmNS, d.type);
        const std::string label = d.type == BushingType::Rubber
                                      ? std::string(routineName(d.routine))
                                  : d.type == BushingType::Linear ? "linear"
                                                                  : "hydro";
        cases.push_back({id,
                         dir,
                         label,
                         entries[id % 3],
                         par,
                         {},
                         solverCalls(static_cast<unsigned>(id), 1500, 1.0)});
        ++id;
    }
    const DirectionDesign& exact = kinds.front();
    const ModelParameters exactParameters = calibrate(exact).parameters;
    // m-N-s (displacements in m), rotational (rx, radians), and a par-list in ARRAY/7
    cases.push_back(
        {id,
         0,
         "exact,m-N-s",
         'f',
         encodeParList(exactParameters, exact.routine, Direction::X, UnitSystem::MNS, exact.type),
         {},
         solverCalls(static_cast<unsigned>(id), 1500, 1e-3)});
    ++id;
    cases.push_back(
        {id,
         3,
         "exact,rx",
         'c',
         encodeParList(exactParameters, exact.routine, Direction::Rx, UnitSystem::MmNS, exact.type),
         {},
         solverCalls(static_cast<unsigned>(id), 1500, kPi / 180.0)});
    ++id;
    cases.push_back(
        {id,
         0,
         "exact,ARRAY/7",
         'F',
         {kParListInArray, 7.0},
         encodeParList(exactParameters, exact.routine, Direction::X, UnitSystem::MmNS, exact.type),
         solverCalls(static_cast<unsigned>(id), 1500, 1.0)});
    ++id;
    // refused: layout version 2 (the library reads 1)
    std::vector<double> refused = cases.front().par;
    refused[0] = 2.0;
    cases.push_back({id,
                     0,
                     "layout-version-2",
                     'c',
                     refused,
                     {},
                     solverCalls(static_cast<unsigned>(id), 5, 1.0)});

    std::FILE* out = std::fopen(argv[1], "w");
    if (!out) {
        std::perror(argv[1]);
        return 1;
    }
    std::fprintf(out, "bushing-fiesub-cases 1 %s\n", argv[2]);
    lib.reset();
    for (const Case& k : cases) write(out, k, lib);
    lib.reset();
    if (std::fclose(out) != 0) {
        std::perror(argv[1]);
        return 1;
    }
    std::printf("%zu cases written to %s\n", cases.size(), argv[1]);
    return 0;
}
