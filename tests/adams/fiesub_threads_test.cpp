// libbushing_fiesub.so called from several threads, as Adams evaluates FIELDs: different
// FIELD ids from 8 threads at once, one FIELD id handed from thread to thread (one at a
// time), and a FIELD whose par-list changes while other threads hold it in their caches.
// Every call's result must equal the single-threaded run of the same calls, bit for bit.
// scripts/setup.sh test also runs this test under ThreadSanitizer.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <random>
#include <thread>
#include <vector>

#include "adams_test_support.hpp"
#include "bushing/core/design/calibration.hpp"
#include "bushing/core/export/adams.hpp"
#include "bushing/core/support/units.hpp"
#include "fiesub.h"

using namespace bushing::core;

namespace {

test::FiesubLibrary& lib() {
    return test::fiesubLibrary();
}

struct Call {
    double t, x, v;
    int dflag, iflag;
};

struct Result {
    double force, dfdx, dfdv;
    bool operator==(const Result& o) const {
        return force == o.force && dfdx == o.dfdx && dfdv == o.dfdv;
    }
};

struct Field {
    int id;
    int direction;
    std::vector<double> par;
    std::vector<Call> calls;
};

// A solver's calls for one FIELD: variable steps, corrector trials (the first with the
// Jacobian), a dependency pass, now and then a step tried and rejected.
std::vector<Call> solverCalls(int seed, int steps) {
    std::mt19937 g(static_cast<unsigned>(seed));
    std::uniform_real_distribution<double> u01(0.0, 1.0);
    const double f1 = 1.0 + 9.0 * u01(g), f2 = 20.0 + 60.0 * u01(g), off = 2.0 * u01(g) - 1.0;
    auto x = [&](double t) {
        return off + 0.6 * std::sin(2.0 * kPi * f1 * t) + 0.1 * std::sin(2.0 * kPi * f2 * t);
    };
    auto v = [&](double t) {
        return 0.6 * 2.0 * kPi * f1 * std::cos(2.0 * kPi * f1 * t) +
               0.1 * 2.0 * kPi * f2 * std::cos(2.0 * kPi * f2 * t);
    };
    std::vector<Call> c;
    double t = 0.0;
    c.push_back({t, x(t), v(t), 0, 1});  // set-up pass
    c.push_back({t, x(t), v(t), 1, 0});
    for (int k = 0; k < steps; ++k) {
        const double h = 1e-5 * std::pow(10.0, 2.0 * u01(g));
        if (u01(g) < 0.1) c.push_back({t + 3.0 * h, x(t + 3.0 * h) + 0.2 * u01(g), 0.0, 1, 0});
        const double tn = t + h;
        c.push_back({tn, x(tn) + 1e-3 * u01(g), v(tn), 1, 0});
        c.push_back({tn, x(tn) + 1e-5 * u01(g), v(tn), 0, 0});
        if (k % 7 == 0) c.push_back({tn, 50.0 * u01(g), 0.0, 0, 1});
        c.push_back({tn, x(tn), v(tn), 0, 0});
        t = tn;
    }
    return c;
}

Result call(const Field& f, const Call& c, const double* par, int npar) {
    const sAdamsField fie{f.id, npar, par, 1, 2};
    double disp[6] = {}, velo[6] = {}, field[6], dfd[36], dfv[36];
    disp[f.direction] = c.x;
    velo[f.direction] = c.v;
    lib().c(&fie, c.t, disp, velo, c.dflag, c.iflag, field, dfd, dfv);
    const int d = f.direction * 7;
    return {field[f.direction], c.dflag ? dfd[d] : 0.0, c.dflag ? dfv[d] : 0.0};
}
Result call(const Field& f, const Call& c) {
    return call(f, c, f.par.data(), static_cast<int>(f.par.size()));
}

// Every model the library runs, in translational directions: each rubber routine, linear,
// hydro; 3 FIELDs of each kind with different excitations.
std::vector<Field> fields(int steps) {
    std::vector<Field> out;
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
    int id = 100;
    for (int rep = 0; rep < 3; ++rep)
        for (const DirectionDesign& d : kinds) {
            const int dir = rep;
            const auto par = encodeParList(calibrate(d).parameters, d.routine,
                                           kAllDirections[static_cast<std::size_t>(dir)],
                                           UnitSystem::MmNS, d.type);
            out.push_back({id, dir, par, solverCalls(id, steps)});
            ++id;
        }
    return out;
}

}  // namespace

TEST(FiesubThreads, DifferentFieldsFromEightThreadsEqualTheSingleThreadedRun) {
    ASSERT_NE(lib().handle, nullptr) << dlerror();
    const std::vector<Field> fs = fields(1500);
    // the single-threaded run
    lib().reset();
    std::vector<std::vector<Result>> reference(fs.size());
    for (std::size_t i = 0; i < fs.size(); ++i)
        for (const Call& c : fs[i].calls) reference[i].push_back(call(fs[i], c));
    // 8 threads, each with its FIELDs in turn (one call each, round robin)
    lib().reset();
    const int threads = 8;
    std::vector<std::vector<Result>> results(fs.size());
    std::vector<std::thread> pool;
    for (int th = 0; th < threads; ++th)
        pool.emplace_back([&, th] {
            std::vector<std::size_t> mine;
            for (std::size_t i = static_cast<std::size_t>(th); i < fs.size(); i += threads)
                mine.push_back(i);
            for (std::size_t k = 0;; ++k) {
                bool any = false;
                for (std::size_t i : mine)
                    if (k < fs[i].calls.size()) {
                        results[i].push_back(call(fs[i], fs[i].calls[k]));
                        any = true;
                    }
                if (!any) break;
            }
        });
    for (auto& t : pool) t.join();
    for (std::size_t i = 0; i < fs.size(); ++i) {
        ASSERT_EQ(results[i].size(), reference[i].size());
        std::size_t differ = 0;
        for (std::size_t k = 0; k < results[i].size(); ++k)
            differ += results[i][k] == reference[i][k] ? 0 : 1;
        EXPECT_EQ(differ, 0u) << "FIELD/" << fs[i].id << ": " << differ << " of "
                              << results[i].size() << " calls differ";
    }
}

TEST(FiesubThreads, OneFieldHandedFromThreadToThreadEqualsTheSingleThreadedRun) {
    // the calls of one FIELD made by thread k % 8 for call k, one thread at a time, while
    // every thread also drives a FIELD of its own
    ASSERT_NE(lib().handle, nullptr) << dlerror();
    const std::vector<Field> fs = fields(600);
    const Field& shared = fs[4];  // variable-frequency (allRoutines order)
    lib().reset();
    std::vector<Result> reference;
    for (const Call& c : shared.calls) reference.push_back(call(shared, c));
    lib().reset();
    const int threads = 8;
    std::vector<Result> results(shared.calls.size());
    std::atomic<std::size_t> turn{0};
    std::vector<std::thread> pool;
    for (int th = 0; th < threads; ++th)
        pool.emplace_back([&, th] {
            const Field& own = fs[static_cast<std::size_t>(th == 4 ? 12 : th)];
            std::size_t ownK = 0;
            for (std::size_t k = static_cast<std::size_t>(th); k < shared.calls.size();
                 k += threads) {
                while (turn.load(std::memory_order_acquire) != k) {
                    if (ownK < own.calls.size()) call(own, own.calls[ownK++]);
                    std::this_thread::yield();
                }
                results[k] = call(shared, shared.calls[k]);
                turn.store(k + 1, std::memory_order_release);
            }
        });
    for (auto& t : pool) t.join();
    std::size_t differ = 0;
    for (std::size_t k = 0; k < results.size(); ++k) differ += results[k] == reference[k] ? 0 : 1;
    EXPECT_EQ(differ, 0u) << differ << " of " << results.size() << " calls differ";
}

TEST(FiesubThreads, AParListChangedByAnotherThreadGivesEveryThreadTheCurrentInstance) {
    // thread A calls FIELD/77 with par-list P, thread B then with Q (the slot is replaced),
    // then A again with P: A must not run on the slot it cached for P (freed before), but
    // on a new instance of P, as a single thread making the same calls does; meanwhile
    // other threads evaluate FIELDs of their own
    ASSERT_NE(lib().handle, nullptr) << dlerror();
    const std::vector<Field> fs = fields(200);
    Field p = fs[0], q = fs[1];
    p.id = q.id = 77;
    q.direction = p.direction;
    q.par[3] = p.par[3];  // the same direction
    // the sequence: blocks of 40 calls alternate between P (thread 0) and Q (thread 1)
    struct Step {
        int thread;
        const Field* field;
        std::size_t call;
    };
    std::vector<Step> seq;
    for (std::size_t b = 0; b * 40 < p.calls.size(); ++b)
        for (std::size_t k = b * 40; k < std::min(p.calls.size(), (b + 1) * 40); ++k)
            seq.push_back(b % 2 == 0 ? Step{0, &p, k} : Step{1, &q, k});
    lib().reset();
    std::vector<Result> reference;
    for (const Step& s : seq) reference.push_back(call(*s.field, s.field->calls[s.call]));
    lib().reset();
    std::vector<Result> results(seq.size());
    std::atomic<std::size_t> turn{0};
    std::atomic<bool> done{false};
    std::vector<std::thread> pool;
    for (int th = 0; th < 2; ++th)
        pool.emplace_back([&, th] {
            for (std::size_t i = 0; i < seq.size(); ++i) {
                if (seq[i].thread != th) continue;
                while (turn.load(std::memory_order_acquire) != i) std::this_thread::yield();
                results[i] = call(*seq[i].field, seq[i].field->calls[seq[i].call]);
                turn.store(i + 1, std::memory_order_release);
            }
        });
    for (int th = 2; th < 8; ++th)
        pool.emplace_back([&, th] {
            const Field& own = fs[static_cast<std::size_t>(th)];
            for (std::size_t k = 0; !done.load(std::memory_order_acquire); ++k)
                call(own, own.calls[k % own.calls.size()]);
        });
    for (int th = 0; th < 2; ++th) pool[static_cast<std::size_t>(th)].join();
    done.store(true, std::memory_order_release);
    for (std::size_t th = 2; th < pool.size(); ++th) pool[th].join();
    std::size_t differ = 0;
    for (std::size_t k = 0; k < results.size(); ++k) differ += results[k] == reference[k] ? 0 : 1;
    EXPECT_EQ(differ, 0u) << differ << " of " << results.size() << " calls differ";
}
