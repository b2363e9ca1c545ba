// A real integrator: SUNDIALS IDA integrates a mass hanging on one bushing, the bushing
// evaluated by libbushing_fiesub.so loaded with dlopen, exactly as a solver calls it
// (residuals at trial states, Newton iterations, error-test failures and retries, the
// Jacobian from IDA's difference quotients or from the library's partials dfddis,
// dfdvel). Gravity from rest gives a preload of 1-2.5 mm, then the base is shaken.
// Checks for every model the library runs: every value finite; the force at every
// accepted step equals the core's simulation of the accepted displacement history
// (0.1 % of peak); the partials agree with difference quotients; and with the library's
// partials as its Jacobian IDA converges at least as well as with its own quotients. The
// same for a rigid subframe on four bushings with all six directions modelled.
#include <gtest/gtest.h>
#include <ida/ida.h>
#include <nvector/nvector_serial.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "../core/test_support.hpp"
#include "adams_test_support.hpp"
#include "bushing/core/design/calibration.hpp"
#include "bushing/core/export/adams.hpp"
#include "bushing/core/model/model.hpp"
#include "bushing/core/model/simulation.hpp"
#include "bushing/core/support/units.hpp"
#include "fiesub.h"

using namespace bushing::core;

namespace {

test::FiesubLibrary& lib() {
    return test::fiesubLibrary();
}

constexpr double kMass = 0.1;   // N s^2/mm (100 kg)
constexpr double kG = 9810.0;   // mm/s^2
constexpr double kShake = 0.4;  // s: the base starts moving
constexpr double kEnd = 1.2;    // s

// Base displacement [mm] and velocity: at rest, then 8 Hz and 23 Hz from zero velocity.
double base(double t) {
    const double s = std::max(t - kShake, 0.0);
    return 0.3 * (1.0 - std::cos(2.0 * kPi * 8.0 * s)) +
           0.05 * (1.0 - std::cos(2.0 * kPi * 23.0 * s));
}
double baseVelocity(double t) {
    const double s = std::max(t - kShake, 0.0);
    return 0.3 * 2.0 * kPi * 8.0 * std::sin(2.0 * kPi * 8.0 * s) +
           0.05 * 2.0 * kPi * 23.0 * std::sin(2.0 * kPi * 23.0 * s);
}

struct Problem {
    int id = 0;
    std::vector<double> par;
    bool allFinite = true;
    // the library at (t, x = z - base, v = w - base'): field[0] (= -F) and the partials
    double field(double t, double x, double v, int dflag, int iflag, double* dfdx = nullptr,
                 double* dfdv = nullptr) {
        const sAdamsField fie{id, static_cast<int>(par.size()), par.data(), 1, 2};
        double disp[6] = {x}, velo[6] = {v}, f[6], dfd[36], dfv[36];
        lib().c(&fie, t, disp, velo, dflag, iflag, f, dfd, dfv);
        if (!std::isfinite(f[0])) allFinite = false;
        if (dflag) {
            if (!std::isfinite(dfd[0]) || !std::isfinite(dfv[0])) allFinite = false;
            if (dfdx) *dfdx = dfd[0];
            if (dfdv) *dfdv = dfv[0];
        }
        return f[0];
    }
};

// y = (z, w): mass position and velocity; residuals z' - w and m w' - field + m g.
int residual(double t, N_Vector y, N_Vector yp, N_Vector r, void* user) {
    auto* p = static_cast<Problem*>(user);
    const double* yv = N_VGetArrayPointer(y);
    const double* ypv = N_VGetArrayPointer(yp);
    double* rv = N_VGetArrayPointer(r);
    const double f = p->field(t, yv[0] - base(t), yv[1] - baseVelocity(t), 0, 0);
    rv[0] = ypv[0] - yv[1];
    rv[1] = kMass * ypv[1] - f + kMass * kG;
    return std::isfinite(f) ? 0 : 1;  // a recoverable failure: IDA retries smaller
}

// J = dr/dy + c_j dr/dy' from the library's partials.
int jacobian(double t, double cj, N_Vector y, N_Vector, N_Vector, SUNMatrix jac, void* user,
             N_Vector, N_Vector, N_Vector) {
    auto* p = static_cast<Problem*>(user);
    const double* yv = N_VGetArrayPointer(y);
    double dfdx = 0.0, dfdv = 0.0;
    p->field(t, yv[0] - base(t), yv[1] - baseVelocity(t), 1, 0, &dfdx, &dfdv);
    SM_ELEMENT_D(jac, 0, 0) = cj;
    SM_ELEMENT_D(jac, 0, 1) = -1.0;
    SM_ELEMENT_D(jac, 1, 0) = -dfdx;
    SM_ELEMENT_D(jac, 1, 1) = kMass * cj - dfdv;
    return 0;
}

struct IdaRun {
    long steps = 0, errorTestFails = 0, convergenceFails = 0, residuals = 0, newton = 0;
    double worstDeviation = 0.0, peakForce = 0.0;  // library vs core, N
    double preloadMm = 0.0;                        // bushing displacement at kShake
    double partialsAgree = 0.0;                    // share of steps whose dF/dx matches
    bool finite = true;
    bool reachedEnd = false;
};

// acceptedCall: after each step, one call at the accepted solution (iflag 0), as a solver
// evaluating its outputs makes it; without it the library's pending state is that of
// IDA's last Newton iterate, and the force at the accepted step is read with a set-up call.
IdaRun integrate(const DirectionDesign& d, bool libraryJacobian, int id, bool acceptedCall) {
    IdaRun out;
    const CalibrationResult cal = calibrate(d);
    Problem p;
    p.id = id;
    p.par = encodeParList(cal.parameters, d.routine, Direction::X, UnitSystem::MmNS, d.type);
    SUNContext ctx = nullptr;
    SUNContext_Create(nullptr, &ctx);
    N_Vector y = N_VNew_Serial(2, ctx), yp = N_VNew_Serial(2, ctx);
    NV_Ith_S(y, 0) = 0.0;  // at rest, unloaded: gravity makes the preload
    NV_Ith_S(y, 1) = 0.0;
    NV_Ith_S(yp, 0) = 0.0;
    NV_Ith_S(yp, 1) = -kG;
    void* ida = IDACreate(ctx);
    IDAInit(ida, residual, 0.0, y, yp);
    IDASStolerances(ida, 1e-6, 1e-8);
    IDASetUserData(ida, &p);
    IDASetMaxNumSteps(ida, 200000);
    IDASetStopTime(ida, kEnd);
    SUNMatrix a = SUNDenseMatrix(2, 2, ctx);
    SUNLinearSolver ls = SUNLinSol_Dense(y, a, ctx);
    IDASetLinearSolver(ida, ls, a);
    if (libraryJacobian) IDASetJacFn(ida, jacobian);

    // the core's simulation of the accepted history, from the same relaxed start (a
    // spring-pot as the library runs it: its Maxwell realisation, exact at IDA's steps)
    const Model m = withSpringPotRealised(Model(cal.parameters));
    ModelState s = m.initialState(0.0, 0.0);
    double xPrev = 0.0;
    long agree = 0, checked = 0;
    double t = 0.0;
    auto accepted = [&](double tn) {
        const double x = NV_Ith_S(y, 0) - base(tn), v = NV_Ith_S(y, 1) - baseVelocity(tn);
        // the accepted step's evaluation (the library recomputes its pending state from
        // the accepted solution), with the partials
        double dfdx = 0.0, dfdv = 0.0;
        const double lib = -p.field(tn, x, v, 1, acceptedCall ? 0 : 1, &dfdx, &dfdv);
        const double ref = m.step(s, tn, x, v);
        out.peakForce = std::max(out.peakForce, std::abs(ref));
        out.worstDeviation = std::max(out.worstDeviation, std::abs(lib - ref));
        // dF/dx against a one-sided quotient in the step's direction (a set-up call)
        const double dx = x - xPrev;
        if (dx != 0.0) {
            const double dq = std::copysign(std::max(1e-3 * std::abs(dx), 1e-10), dx);
            const double quotient = (-p.field(tn, x + dq, v, 0, 1) - lib) / dq;
            ++checked;
            if (std::abs(quotient - -dfdx) <= 1e-3 * std::abs(dfdx)) ++agree;
        }
        xPrev = x;
        if (std::abs(tn - kShake) < 1e-12 || (tn < kShake)) out.preloadMm = x;
    };
    accepted(0.0);
    while (t < kEnd) {
        const int flag = IDASolve(ida, kEnd, &t, y, yp, IDA_ONE_STEP);
        if (flag < 0) break;
        accepted(t);
        if (flag == IDA_TSTOP_RETURN) break;
    }
    out.reachedEnd = t >= kEnd - 1e-12;
    IDAGetNumSteps(ida, &out.steps);
    IDAGetNumErrTestFails(ida, &out.errorTestFails);
    IDAGetNumNonlinSolvConvFails(ida, &out.convergenceFails);
    IDAGetNumResEvals(ida, &out.residuals);
    IDAGetNumNonlinSolvIters(ida, &out.newton);
    out.finite = p.allFinite;
    out.partialsAgree = checked ? static_cast<double>(agree) / static_cast<double>(checked) : 0.0;
    IDAFree(&ida);
    SUNLinSolFree(ls);
    SUNMatDestroy(a);
    N_VDestroy(y);
    N_VDestroy(yp);
    SUNContext_Free(&ctx);
    return out;
}

}  // namespace

TEST(FiesubIda, MassOnOneBushingUnderGravityWithAShakenBase) {
    ASSERT_NE(lib().handle, nullptr) << dlerror();
    lib().reset();
    int id = 300;
    long fails[2] = {0, 0};  // convergence failures over every model: DQ, partials
    std::printf("%-18s %-9s %6s %5s %5s %6s %7s %9s %8s %8s\n", "model", "Jacobian", "steps", "etf",
                "ncf", "newton", "res", "preload", "dev/peak", "dF/dx ok");
    for (const test::ModelKind& k : test::everyModel()) {
        IdaRun runs[3];
        for (int j = 0; j < 3; ++j) {
            const IdaRun r = integrate(k.design, j == 1, id++, j < 2);
            runs[j] = r;
            std::printf("%-18s %-9s %6ld %5ld %5ld %6ld %7ld %7.3f mm %8.1e %7.1f%%\n", k.label,
                        j == 0 ? "DQ" : (j == 1 ? "partials" : "DQ,noacc"), r.steps,
                        r.errorTestFails, r.convergenceFails, r.newton, r.residuals, r.preloadMm,
                        r.worstDeviation / r.peakForce, 100.0 * r.partialsAgree);
            EXPECT_TRUE(r.reachedEnd) << k.label;
            EXPECT_TRUE(r.finite) << k.label;
            EXPECT_LT(r.worstDeviation, 1e-3 * r.peakForce) << k.label;
            EXPECT_LT(r.preloadMm, -0.5) << k.label;  // the mass hangs on a preload
            EXPECT_GT(r.partialsAgree, 0.98) << k.label;
        }
        // the library's partials let IDA converge at least as well as its quotients: per
        // model in Newton iterations per step (below), and in convergence failures summed
        // over every model (after the loop)
        fails[0] += runs[0].convergenceFails;
        fails[1] += runs[1].convergenceFails;
        // (Newton iterations per step; the step counts differ by the error control's
        // response to slightly different iterates, either way)
        const double perStep[2] = {
            static_cast<double>(runs[0].newton) / static_cast<double>(runs[0].steps),
            static_cast<double>(runs[1].newton) / static_cast<double>(runs[1].steps)};
        EXPECT_LE(perStep[1], 1.05 * perStep[0]) << k.label;
    }
    // Per model the failure counts are a few in 4,000 steps and move by several with a
    // round-off change to the calibration, either Jacobian (a calibration differing in
    // the tenth digit moved "original" from 9 (DQ) / 7 (partials) to 4 / 11): summed over
    // the eight models the comparison is not noise.
    std::printf("convergence failures, all models: DQ %ld, partials %ld\n", fails[0], fails[1]);
    EXPECT_LE(static_cast<double>(fails[1]), 1.25 * static_cast<double>(fails[0]) + 3.0);
}

namespace {

// A rigid subframe (300 kg) on four bushings at (+-400, +-300, 0) mm, each with all six
// directions modelled (24 FIELDs: every rubber routine, linear and hydro, translational
// and rotational), under gravity (-z) from rest; from 0.3 s the ground moves in x and z
// and pitches about y. Kinematics linearised in the rotations (small angles): marker I at
// corner r of the subframe, J on the ground at the same point, disp = (u + th x r - the
// ground's motion at r, th - the ground's rotation), in J's (= global) axes.
struct Subframe {
    static constexpr double kMassSf = 0.3;                             // N s^2/mm
    static constexpr double kInertia[3] = {9000.0, 16000.0, 25000.0};  // N mm s^2
    static constexpr double kCorner[4][3] = {
        {400.0, 300.0, 0.0}, {-400.0, 300.0, 0.0}, {-400.0, -300.0, 0.0}, {400.0, -300.0, 0.0}};
    struct Fld {
        int id;
        int corner, direction;
        std::vector<double> par;
        Model model;
        ModelState state;
        double peak = 0.0, worst = 0.0;
    };
    std::vector<Fld> fields;
    bool allFinite = true;

    static void ground(double t, double g[6], double gv[6]) {
        const double s = std::max(t - 0.3, 0.0), w1 = 2.0 * kPi * 5.0, w2 = 2.0 * kPi * 9.0,
                     w3 = 2.0 * kPi * 13.0;
        for (int i = 0; i < 6; ++i) g[i] = gv[i] = 0.0;
        g[0] = 0.2 * (1.0 - std::cos(w1 * s));
        gv[0] = 0.2 * w1 * std::sin(w1 * s);
        g[2] = 0.3 * (1.0 - std::cos(w2 * s));
        gv[2] = 0.3 * w2 * std::sin(w2 * s);
        g[4] = 5e-4 * (1.0 - std::cos(w3 * s));  // pitch [rad]
        gv[4] = 5e-4 * w3 * std::sin(w3 * s);
    }
    // disp, velo of corner c's I marker relative to J from q = (u, th), qd
    static void relative(int c, double t, const double* q, const double* qd, double d[6],
                         double v[6]) {
        const double* r = kCorner[c];
        double g[6], gv[6];
        ground(t, g, gv);
        // th x r and the ground rotation's (0, phi, 0) x r
        auto cross = [&](const double* a, double out[3]) {
            out[0] = a[1] * r[2] - a[2] * r[1];
            out[1] = a[2] * r[0] - a[0] * r[2];
            out[2] = a[0] * r[1] - a[1] * r[0];
        };
        double tr[3], tv[3], gr[3], gvr[3];
        cross(q + 3, tr);
        cross(qd + 3, tv);
        cross(g + 3, gr);
        cross(gv + 3, gvr);
        for (int i = 0; i < 3; ++i) {
            d[i] = q[i] + tr[i] - g[i] - gr[i];
            v[i] = qd[i] + tv[i] - gv[i] - gvr[i];
            d[3 + i] = q[3 + i] - g[3 + i];
            v[3 + i] = qd[3 + i] - gv[3 + i];
        }
    }
    // generalised force Q (6) from the 24 FIELDs; with partials, dQ/dq and dQ/dqd (6x6)
    void load(double t, const double* q, const double* qd, double Q[6], double* dQdq, double* dQdv,
              int iflag = 0) {
        for (int i = 0; i < 6; ++i) Q[i] = 0.0;
        if (dQdq)
            for (int i = 0; i < 36; ++i) dQdq[i] = dQdv[i] = 0.0;
        for (int c = 0; c < 4; ++c) {
            double d[6], v[6], f[6] = {};
            double kd[6] = {}, kv[6] = {};
            relative(c, t, q, qd, d, v);
            for (Fld& fl : fields) {
                if (fl.corner != c) continue;
                const sAdamsField fie{fl.id, static_cast<int>(fl.par.size()), fl.par.data(), 1, 2};
                double out[6], dfd[36], dfv[36];
                lib().c(&fie, t, d, v, dQdq ? 1 : 0, iflag, out, dfd, dfv);
                f[fl.direction] = out[fl.direction];
                if (!std::isfinite(out[fl.direction])) allFinite = false;
                if (dQdq) {
                    kd[fl.direction] = dfd[fl.direction * 7];
                    kv[fl.direction] = dfv[fl.direction * 7];
                }
            }
            // Q = B^T f, B = [[I, -[r]x], [0, I]]: forces, and torques plus r x f
            const double* r = kCorner[c];
            Q[0] += f[0];
            Q[1] += f[1];
            Q[2] += f[2];
            Q[3] += f[3] + r[1] * f[2] - r[2] * f[1];
            Q[4] += f[4] + r[2] * f[0] - r[0] * f[2];
            Q[5] += f[5] + r[0] * f[1] - r[1] * f[0];
            if (dQdq) {
                // B (6x6, row-major) and B^T diag(k) B
                double b[36] = {};
                for (int i = 0; i < 6; ++i) b[i * 6 + i] = 1.0;
                // -[r]x: rows 0..2, columns 3..5
                b[0 * 6 + 4] = r[2];
                b[0 * 6 + 5] = -r[1];
                b[1 * 6 + 3] = -r[2];
                b[1 * 6 + 5] = r[0];
                b[2 * 6 + 3] = r[1];
                b[2 * 6 + 4] = -r[0];
                for (int i = 0; i < 6; ++i)
                    for (int j = 0; j < 6; ++j)
                        for (int k = 0; k < 6; ++k) {
                            dQdq[i * 6 + j] += b[k * 6 + i] * kd[k] * b[k * 6 + j];
                            dQdv[i * 6 + j] += b[k * 6 + i] * kv[k] * b[k * 6 + j];
                        }
            }
        }
    }
};

int subframeResidual(double t, N_Vector y, N_Vector yp, N_Vector r, void* user) {
    auto* s = static_cast<Subframe*>(user);
    const double* yv = N_VGetArrayPointer(y);
    const double* ypv = N_VGetArrayPointer(yp);
    double* rv = N_VGetArrayPointer(r);
    double Q[6];
    s->load(t, yv, yv + 6, Q, nullptr, nullptr);
    for (int i = 0; i < 6; ++i) rv[i] = ypv[i] - yv[6 + i];
    for (int i = 0; i < 3; ++i) {
        rv[6 + i] = Subframe::kMassSf * ypv[6 + i] - Q[i] + (i == 2 ? Subframe::kMassSf * kG : 0.0);
        rv[9 + i] = Subframe::kInertia[i] * ypv[9 + i] - Q[3 + i];
    }
    for (int i = 0; i < 12; ++i)
        if (!std::isfinite(rv[i])) return 1;
    return 0;
}

int subframeJacobian(double t, double cj, N_Vector y, N_Vector, N_Vector, SUNMatrix jac, void* user,
                     N_Vector, N_Vector, N_Vector) {
    auto* s = static_cast<Subframe*>(user);
    const double* yv = N_VGetArrayPointer(y);
    double Q[6], dq[36], dv[36];
    s->load(t, yv, yv + 6, Q, dq, dv);
    SUNMatZero(jac);
    for (int i = 0; i < 6; ++i) {
        SM_ELEMENT_D(jac, i, i) = cj;
        SM_ELEMENT_D(jac, i, 6 + i) = -1.0;
        const double m = i < 3 ? Subframe::kMassSf : Subframe::kInertia[i - 3];
        for (int j = 0; j < 6; ++j) {
            SM_ELEMENT_D(jac, 6 + i, j) = -dq[i * 6 + j];
            SM_ELEMENT_D(jac, 6 + i, 6 + j) = -dv[i * 6 + j] + (i == j ? cj * m : 0.0);
        }
    }
    return 0;
}

IdaRun integrateSubframe(bool libraryJacobian, int firstId, bool acceptedCall) {
    IdaRun out;
    Subframe sf;
    const std::vector<test::ModelKind> kinds = test::everyModel();
    int id = firstId;
    for (int c = 0; c < 4; ++c)
        for (int d = 0; d < 6; ++d) {
            const test::ModelKind& k = kinds[static_cast<std::size_t>(c * 6 + d) % kinds.size()];
            auto par = encodeParList(calibrate(k.design).parameters, k.design.routine,
                                     kAllDirections[static_cast<std::size_t>(d)], UnitSystem::MmNS,
                                     k.design.type);
            // the core model of the same par-list (its own units: rad for rotations), the
            // spring-pot as the library runs it
            Model m = withSpringPotRealised(
                Model(decodeParList(par.data(), static_cast<int>(par.size())).modelUnits.values));
            ModelState st = m.initialState(0.0, 0.0);
            sf.fields.push_back({id++, c, d, std::move(par), std::move(m), std::move(st)});
        }
    SUNContext ctx = nullptr;
    SUNContext_Create(nullptr, &ctx);
    N_Vector y = N_VNew_Serial(12, ctx), yp = N_VNew_Serial(12, ctx);
    N_VConst(0.0, y);
    N_VConst(0.0, yp);
    NV_Ith_S(yp, 8) = -kG;  // released at rest: falls onto the bushings
    void* ida = IDACreate(ctx);
    IDAInit(ida, subframeResidual, 0.0, y, yp);
    IDASStolerances(ida, 1e-6, 1e-8);
    IDASetUserData(ida, &sf);
    IDASetMaxNumSteps(ida, 200000);
    const double end = 0.8;
    IDASetStopTime(ida, end);
    SUNMatrix a = SUNDenseMatrix(12, 12, ctx);
    SUNLinearSolver ls = SUNLinSol_Dense(y, a, ctx);
    IDASetLinearSolver(ida, ls, a);
    if (libraryJacobian) IDASetJacFn(ida, subframeJacobian);
    auto accepted = [&](double tn) {
        const double* q = N_VGetArrayPointer(y);
        double Q[6];
        if (acceptedCall) sf.load(tn, q, q + 6, Q, nullptr, nullptr);  // the accepted step's call
        for (Subframe::Fld& fl : sf.fields) {
            double d[6], v[6], field[6], dfd[36], dfv[36];
            Subframe::relative(fl.corner, tn, q, q + 6, d, v);
            const sAdamsField fie{fl.id, static_cast<int>(fl.par.size()), fl.par.data(), 1, 2};
            lib().c(&fie, tn, d, v, 0, 1, field, dfd, dfv);  // read back, nothing stored
            const double ref = fl.model.step(fl.state, tn, d[fl.direction], v[fl.direction]);
            fl.peak = std::max(fl.peak, std::abs(ref));
            fl.worst = std::max(fl.worst, std::abs(-field[fl.direction] - ref));
        }
        if (tn <= 0.3) out.preloadMm = q[2];
    };
    accepted(0.0);
    double t = 0.0;
    while (t < end) {
        const int flag = IDASolve(ida, end, &t, y, yp, IDA_ONE_STEP);
        if (flag < 0) break;
        accepted(t);
        if (flag == IDA_TSTOP_RETURN) break;
    }
    out.reachedEnd = t >= end - 1e-12;
    IDAGetNumSteps(ida, &out.steps);
    IDAGetNumErrTestFails(ida, &out.errorTestFails);
    IDAGetNumNonlinSolvConvFails(ida, &out.convergenceFails);
    IDAGetNumResEvals(ida, &out.residuals);
    IDAGetNumNonlinSolvIters(ida, &out.newton);
    out.finite = sf.allFinite;
    for (const Subframe::Fld& fl : sf.fields)
        out.worstDeviation = std::max(out.worstDeviation, fl.peak > 0.0 ? fl.worst / fl.peak : 0.0);
    out.peakForce = 1.0;  // worstDeviation is per FIELD peak already
    IDAFree(&ida);
    SUNLinSolFree(ls);
    SUNMatDestroy(a);
    N_VDestroy(y);
    N_VDestroy(yp);
    SUNContext_Free(&ctx);
    return out;
}

}  // namespace

TEST(FiesubIda, RigidSubframeOnFourBushingsWithAllSixDirections) {
    ASSERT_NE(lib().handle, nullptr) << dlerror();
    lib().reset();
    IdaRun runs[3];
    for (int j = 0; j < 3; ++j) {
        const IdaRun r = integrateSubframe(j == 1, 600 + 100 * j, j < 2);
        runs[j] = r;
        std::printf(
            "subframe, %-8s: %ld steps, %ld error-test failures, %ld "
            "convergence failures, %ld Newton iterations, sag %.3f mm, worst deviation "
            "%.1e of a FIELD's peak\n",
            j == 0 ? "DQ" : (j == 1 ? "partials" : "DQ,noacc"), r.steps, r.errorTestFails,
            r.convergenceFails, r.newton, r.preloadMm, r.worstDeviation);
        EXPECT_TRUE(r.reachedEnd);
        EXPECT_TRUE(r.finite);
        EXPECT_LT(r.worstDeviation, 1e-3);
        EXPECT_LT(r.preloadMm, -0.3);
    }
    EXPECT_LE(runs[1].convergenceFails, runs[0].convergenceFails + 2);
    const double perStep[2] = {
        static_cast<double>(runs[0].newton) / static_cast<double>(runs[0].steps),
        static_cast<double>(runs[1].newton) / static_cast<double>(runs[1].steps)};
    EXPECT_LE(perStep[1], 1.05 * perStep[0]);
}
