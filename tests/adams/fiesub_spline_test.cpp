// The FIESUB library with a table curve's SPLINE read through the Adams spline utility, as
// inside Adams. This executable exports c_gtaray and c_akispl (ENABLE_EXPORTS), as the
// solver does: its c_akispl is an Akima spline (H. Akima, "A new method of interpolation and
// smooth curve fitting based on local procedures", J. ACM 17(4), 1970) of the exported
// SPLINE statement's X and Y as parsed from the text, written here from Akima's formulas and
// independent of the core. (Its own executable: the library binds the utilities once per
// process, and adams_tests checks the library without c_akispl.)
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <map>
#include <vector>

#include "elastic_kinds_support.hpp"

using namespace bushing::core;

namespace {

std::map<int, std::vector<double>>& arrays() {
    static std::map<int, std::vector<double>> a;
    return a;
}

// Akima's interpolant of one curve: the slope at point i from the chords' slopes m,
// t_i = (|m_{i+1} - m_i| m_{i-1} + |m_{i-1} - m_{i-2}| m_i) / (|m_{i+1} - m_i| +
// |m_{i-1} - m_{i-2}|) (the mean of m_{i-1} and m_i where both weights vanish), two chords
// added at each end by Akima's parabola rule (m_{-1} = 2 m_0 - m_1, ...), a cubic Hermite
// piece on each interval. Beyond the ends: the end slopes' lines.
struct Akima {
    std::vector<double> x, y, t;
    Akima() = default;
    Akima(std::vector<double> xs, std::vector<double> ys) : x(std::move(xs)), y(std::move(ys)) {
        const std::size_t n = x.size();
        std::vector<double> m(n + 3);  // m[k + 2] is the chord k (k = -2 .. n)
        for (std::size_t k = 0; k + 1 < n; ++k) m[k + 2] = (y[k + 1] - y[k]) / (x[k + 1] - x[k]);
        m[1] = 2.0 * m[2] - m[3];
        m[0] = 2.0 * m[1] - m[2];
        m[n + 1] = 2.0 * m[n] - m[n - 1];
        m[n + 2] = 2.0 * m[n + 1] - m[n];
        t.resize(n);
        for (std::size_t i = 0; i < n; ++i) {
            const double a = std::abs(m[i + 3] - m[i + 2]), b = std::abs(m[i + 1] - m[i]);
            t[i] =
                a + b > 0.0 ? (a * m[i + 1] + b * m[i + 2]) / (a + b) : 0.5 * (m[i + 1] + m[i + 2]);
        }
    }
    // value (iord 0) or slope (iord 1) at xv
    double at(double xv, int iord) const {
        const std::size_t n = x.size();
        if (xv <= x[0]) return iord == 0 ? y[0] + t[0] * (xv - x[0]) : t[0];
        if (xv >= x[n - 1]) return iord == 0 ? y[n - 1] + t[n - 1] * (xv - x[n - 1]) : t[n - 1];
        const std::size_t i =
            static_cast<std::size_t>(std::upper_bound(x.begin(), x.end(), xv) - x.begin()) - 1;
        const double h = x[i + 1] - x[i], s = (xv - x[i]) / h;
        const double d = (y[i + 1] - y[i]) / h;
        // Hermite: y_i + t_i h s + (3d - 2t_i - t_{i+1}) h s^2 + (t_i + t_{i+1} - 2d) h s^3
        const double c2 = 3.0 * d - 2.0 * t[i] - t[i + 1], c3 = t[i] + t[i + 1] - 2.0 * d;
        if (iord == 0) return y[i] + h * s * (t[i] + s * (c2 + s * c3));
        return t[i] + s * (2.0 * c2 + 3.0 * s * c3);
    }
};

std::map<int, Akima>& splines() {
    static std::map<int, Akima> s;
    return s;
}
int& akisplCalls() {
    static int n = 0;
    return n;
}

void serve(const test::ExportedStatements& e) {
    arrays() = e.arrays;
    splines().clear();
    for (const auto& [id, xy] : e.splines) splines()[id] = Akima(xy.first, xy.second);
}

}  // namespace

extern "C" __attribute__((visibility("default"))) void c_gtaray(int id, double* array, int* number,
                                                                int* istat) {
    const auto it = arrays().find(id);
    if (it == arrays().end()) {
        *number = 0;
        *istat = -1;
        return;
    }
    std::copy(it->second.begin(), it->second.end(), array);
    *number = static_cast<int>(it->second.size());
    *istat = 0;
}

// slv_c_utils.h: void c_akispl(double xval, double zval, int id, int iord, double *array,
// int *errflg); errflg set for a SPLINE the dataset does not have.
extern "C" __attribute__((visibility("default"))) void c_akispl(double xval, double zval, int id,
                                                                int iord, double* array,
                                                                int* errflg) {
    ++akisplCalls();
    const auto it = splines().find(id);
    if (it == splines().end() || zval != 0.0 || iord < 0 || iord > 1) {
        *errflg = 1;
        return;
    }
    array[0] = it->second.at(xval, iord);
    array[1] = array[2] = 0.0;
    *errflg = 0;
}

// The SPLINE's samples: Akima's spline of them is the core's curve (scales, preload, end
// lines) to kSplineSampleTolerance x 10 of the table's peak, over 3 spans beyond the table.
// Also without a point at zero, where the side scales' corner falls inside a cubic piece.
TEST(FiesubSpline, AkimaOfTheSplineIsTheCoresCurve) {
    Design noZero = test::tableDesign();
    auto& points = noZero.directions.at(Direction::X).elastic.table;
    points.erase(points.begin() + 4);  // (0, 40)
    for (const auto& [d, u] :
         {std::pair{test::tableDesign(), UnitSystem::MmNS},
          std::pair{test::tableDesign(), UnitSystem::MNS}, std::pair{noZero, UnitSystem::MmNS}}) {
        SCOPED_TRACE(unitSystemName(u) + ", " +
                     std::to_string(d.directions.at(Direction::X).elastic.table.size()) +
                     " points");
        const test::ExportedStatements e = test::exported(d, u, 60);
        ASSERT_TRUE(e.splines.count(60));
        const auto& [xs, ys] = e.splines.at(60);
        const Akima a(xs, ys);
        const double perMm = u == UnitSystem::MNS ? 1e-3 : 1.0;
        const ElasticCurve curve(d.directions.at(Direction::X).elastic);
        const double peak = std::max(std::abs(curve.forceN(-6.0)), std::abs(curve.forceN(5.0)));
        double worst = 0.0, where = 0.0;
        for (int k = 0; k <= 200000; ++k) {
            const double x = -6.0 - 33.0 + 2.0 * 33.0 * 1.1 * k / 200000.0;  // -39 .. 33.6 mm
            const double dev = std::abs(a.at(x * perMm, 0) - curve.forceN(x));
            if (dev > worst) {
                worst = dev;
                where = x;
            }
        }
        std::cout << "SPLINE (" << xs.size() << " points), Akima vs the core's curve, "
                  << unitSystemName(u) << ": worst " << worst / peak << " of the peak at " << where
                  << " mm\n";
        EXPECT_LE(worst / peak, 10.0 * kSplineSampleTolerance);
        EXPECT_LE(xs.front(), -6.0 * perMm - 10.0 * 11.0 * perMm);  // 10 spans out
        EXPECT_GE(xs.back(), 5.0 * perMm + 10.0 * 11.0 * perMm);
    }
}

// With c_akispl the library takes the elastic force and tangent from the SPLINE: its forces
// match the core's (the designer's Steffen curve) within 0.05 % of the peak, and the spline
// utility is what it called.
TEST(FiesubSpline, LibraryWithTheSplineUtilityMatchesTheCoreWithinTheTolerance) {
    auto& lib = test::fiesubLibrary();
    ASSERT_NE(lib.handle, nullptr) << dlerror();
    const Design d = test::tableDesign();
    for (UnitSystem u : {UnitSystem::MmNS, UnitSystem::MNS}) {
        SCOPED_TRACE(unitSystemName(u));
        const test::ExportedStatements e = test::exported(d, u, 70);
        serve(e);
        lib.reset();
        akisplCalls() = 0;
        double peak = 0.0;
        const double worst = test::worstLibraryVsCore(d, e.field(), u, 0.5, 6.0, 3.0, &peak);
        std::cout << "table with c_akispl, " << unitSystemName(u)
                  << ": worst |library - core| = " << worst << " of the peak " << peak << " N\n";
        EXPECT_LE(worst, 5e-4);
        EXPECT_GT(akisplCalls(), 1200);  // every evaluation read the SPLINE
        EXPECT_STREQ(lib.lastError(70), "");
        // and a SPLINE of another curve changes the forces: the SPLINE is what is read
        auto other = e;
        for (double& y : other.splines.at(70).second) y *= 1.01;
        serve(other);
        lib.reset();
        EXPECT_GT(test::worstLibraryVsCore(d, e.field(), u, 0.5, 6.0, 3.0), 5e-3);
    }
}

// A FIELD whose par-list names a SPLINE the dataset lacks stops with a message (c_akispl
// reports the error), never running on another curve.
TEST(FiesubSpline, AMissingSplineIsALoudError) {
    auto& lib = test::fiesubLibrary();
    ASSERT_NE(lib.handle, nullptr) << dlerror();
    const test::ExportedStatements e = test::exported(test::tableDesign(), UnitSystem::MmNS, 80);
    serve(e);
    splines().clear();
    lib.reset();
    const AdmStatement& f = e.field();
    sAdamsField fie{f.id, static_cast<int>(f.userConstants.size()), f.userConstants.data(), 1, 2};
    double disp[6] = {}, velo[6] = {}, out[6], dfd[36], dfv[36];
    lib.c(&fie, 0.0, disp, velo, 1, 0, out, dfd, dfv);
    EXPECT_TRUE(std::isnan(out[0]));
    EXPECT_NE(std::string(lib.lastError(80)).find("SPLINE/80"), std::string::npos)
        << lib.lastError(80);
}

// The partial dF/dx with the SPLINE: the spline's slope (c_akispl, iord 1) in place of the
// model's elastic tangent, consistent with the forces' finite differences (iflag 1 probes,
// which store nothing), on both sides of zero and beyond the table.
TEST(FiesubSpline, PartialsMatchFiniteDifferences) {
    auto& lib = test::fiesubLibrary();
    ASSERT_NE(lib.handle, nullptr) << dlerror();
    const test::ExportedStatements e = test::exported(test::tableDesign(), UnitSystem::MmNS, 90);
    serve(e);
    lib.reset();
    const AdmStatement& f = e.field();
    sAdamsField fie{f.id, static_cast<int>(f.userConstants.size()), f.userConstants.data(), 1, 2};
    double disp[6] = {}, velo[6] = {}, field[6], dfd[36], dfv[36];
    double t = 0.0;
    for (int i = 0; i <= 100; ++i) {
        t = i * 1e-3;
        disp[0] = 0.5 * std::sin(2 * kPi * 2.0 * t);
        velo[0] = 0.5 * 2 * kPi * 2.0 * std::cos(2 * kPi * 2.0 * t);
        lib.c(&fie, t, disp, velo, 0, 0, field, dfd, dfv);
    }
    for (double x : {-3.3, -0.4, 0.3, 2.7, 5.5}) {
        const double tn = t + 1e-3, v = velo[0];
        double d0[6] = {x, 0, 0, 0, 0, 0}, v0[6] = {v, 0, 0, 0, 0, 0};
        lib.c(&fie, tn, d0, v0, 1, 1, field, dfd, dfv);
        const double jx = dfd[0];
        const double h = 1e-6;
        double fp[6], fm[6], s1[36], s2[36];
        double dp[6] = {x + h, 0, 0, 0, 0, 0}, dm[6] = {x - h, 0, 0, 0, 0, 0};
        lib.c(&fie, tn, dp, v0, 0, 1, fp, s1, s2);
        lib.c(&fie, tn, dm, v0, 0, 1, fm, s1, s2);
        EXPECT_NEAR(jx, (fp[0] - fm[0]) / (2 * h), 1e-4 * std::abs(jx)) << "x " << x;
        EXPECT_LT(jx, 0.0);
    }
}
