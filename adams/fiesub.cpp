// The Adams FIELD user subroutine on FieldInstance (state scheme documented in
// field_instance.hpp and the README).
#include "fiesub.h"

#include <atomic>
#include <cstdio>
#include <cstring>
#include <limits>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "adams_utilities.hpp"
#include "array_parlist.hpp"
#include "field_instance.hpp"

namespace {

using bushing::adams::FieldInstance;

struct Slot {
    std::vector<double> par;  // the par-list the instance was built from
    std::optional<FieldInstance> instance;
    std::string error;
};

// The utilities in use: a harness's (bushing_fiesub_set_host), else Adams's, else none.
BushingFiesubHost gHost{};
template <class F>
F pick(F installed, F adams) {
    return installed ? installed : adams;
}
BushingFiesubHost host() {
    const bushing::adams::AdamsUtilities& a = bushing::adams::adamsUtilities();
    return {pick(gHost.errmes, a.errmes),
            pick(gHost.usrmes, a.usrmes),
            pick(gHost.serializeIntegers, a.serializeIntegers),
            pick(gHost.unserializeIntegers, a.unserializeIntegers),
            pick(gHost.serializeDoubles, a.serializeDoubles),
            pick(gHost.unserializeDoubles, a.unserializeDoubles)};
}

// A FIELD that cannot run stops the analysis: ERRMES with endflg "STOP" in Adams (the
// message goes to the message file, the run ends), stderr elsewhere. Should either return,
// the field's outputs are NaN from then on, which no integrator accepts silently.
void reportError(int id, const std::string& what) {
    const std::string msg = "bushing_fiesub: FIELD/" + std::to_string(id) + ": " + what +
                            "; the analysis cannot go on with this FIELD";
    if (auto errmes = host().errmes) {
        errmes(1, msg.c_str(), id, "STOP");
    } else {
        std::fprintf(stderr, "%s\n", msg.c_str());
        std::fflush(stderr);
    }
}

// The first-call report: one line a user checks in the .msg file.
void reportDecoded(int id, const FieldInstance& f) {
    const std::string msg = "bushing_fiesub: FIELD/" + std::to_string(id) + " runs " + f.summary();
    if (auto usrmes = host().usrmes) {
        usrmes(1, msg.c_str(), id, "INFO");
    } else {
        std::fprintf(stderr, "%s\n", msg.c_str());
    }
}

void fillNaN(bool dflag, double* field, double* dfddis, double* dfdvel) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    for (int i = 0; i < 6; ++i) field[i] = nan;
    if (dflag)
        for (int i = 0; i < 36; ++i) dfddis[i] = dfdvel[i] = nan;
}

// Threads. Adams evaluates FIELDs from several threads, each FIELD id from one thread at a
// time (never the same id concurrently). The common path (a FIELD called again by a thread
// that called it before) takes no lock and allocates nothing: a per-thread cache, checked
// against a global generation. The registry (id -> slot) changes under gMutex only, and
// every change (a FIELD whose par-list changed, a reset) bumps the generation, so that no
// thread keeps using a cached slot that the registry no longer holds. A slot replaced for
// a new par-list is retired, not freed: a thread whose cache still pointed at it (it checked
// the generation just before the bump) finishes its call on valid memory. Retired slots
// are freed by bushing_fiesub_reset, which must not run while another thread evaluates.
std::mutex gMutex;
std::unordered_map<int, std::unique_ptr<Slot>>& registry() {
    static std::unordered_map<int, std::unique_ptr<Slot>> r;
    return r;
}
std::vector<std::unique_ptr<Slot>>& retired() {
    static std::vector<std::unique_ptr<Slot>> r;
    return r;
}
std::atomic<unsigned> gGeneration{1};

// Per-thread cache of the slots a thread calls, direct-mapped on the FIELD id: a thread
// that evaluates several FIELDs in turn finds each without a lock. The PAR array of a FIELD
// does not change during a run; its address and length identify it on the fast path, and
// a different array is compared by content.
struct CacheEntry {
    int id = 0;
    int npar = -1;
    const double* par = nullptr;
    Slot* slot = nullptr;
    unsigned generation = 0;
};
constexpr int kCacheSize = 32;  // a power of two
thread_local CacheEntry tCache[kCacheSize];

bool samePar(const Slot& s, const double* par, int npar) {
    return static_cast<int>(s.par.size()) == npar &&
           (npar == 0 || std::memcmp(s.par.data(), par, sizeof(double) * npar) == 0);
}

// The registry's side of slotFor: a FIELD this thread has not called yet (or whose par-list
// or generation changed). Out of line and cold, so that the common path stays a few
// instructions without the registers and stack this one needs.
[[gnu::noinline, gnu::cold]] Slot& registeredSlot(CacheEntry& c, int id, const double* par,
                                                  int npar) {
    Slot* created = nullptr;
    {
        std::lock_guard<std::mutex> lock(gMutex);
        auto& r = registry();
        auto& slot = r[id];
        if (!slot || !samePar(*slot, par, npar)) {
            auto fresh = std::make_unique<Slot>();
            fresh->par.assign(par, par + (npar > 0 ? npar : 0));
            try {
                // USER(0, id): the par-list is ARRAY/id (array_parlist.hpp)
                const std::vector<double> list = bushing::adams::resolveParList(par, npar);
                fresh->instance.emplace(list.data(), static_cast<int>(list.size()));
                // a table's SPLINE, through Adams' c_akispl where it is present
                fresh->instance->readElasticFromSpline(bushing::adams::adamsUtilities().akispl);
            } catch (const std::exception& e) {
                fresh->instance.reset();  // (a SPLINE it cannot read: no instance either)
                fresh->error = e.what();
            }
            if (slot) {
                retired().push_back(std::move(slot));
                gGeneration.fetch_add(1, std::memory_order_acq_rel);  // other threads look again
            }
            slot = std::move(fresh);
            created = slot.get();
        }
        c.id = id;
        c.par = par;
        c.npar = npar;
        c.slot = slot.get();
        c.generation = gGeneration.load(std::memory_order_acquire);
    }
    // reported outside the lock: ERRMES with STOP need not return
    if (created && created->instance) reportDecoded(id, *created->instance);
    if (created && !created->instance)
        reportError(id, "the par-list cannot be used: " + created->error +
                            " (FUNCTION = USER(...) must follow the par-list layout of the "
                            "README's Export to MSC Adams section)");
    return *c.slot;
}

inline Slot& slotFor(int id, const double* par, int npar) {
    CacheEntry& c = tCache[static_cast<unsigned>(id) & (kCacheSize - 1)];
    const unsigned generation = gGeneration.load(std::memory_order_acquire);
    const bool cached =
        c.slot && c.id == id && c.par == par && c.npar == npar && c.generation == generation;
    if (cached) [[likely]]
        return *c.slot;
    return registeredSlot(c, id, par, npar);
}

// SAVE (iflag 7) and RELOAD (iflag 9): this FIELD's state through the serialisation
// utilities; the field returned is zero.
[[gnu::noinline, gnu::cold]] void saveOrReload(int id, Slot& s, int iflag, bool dflag,
                                               double* field, double* dfddis, double* dfdvel) {
    for (int i = 0; i < 6; ++i) field[i] = 0.0;
    if (dflag)
        for (int i = 0; i < 36; ++i) dfddis[i] = dfdvel[i] = 0.0;
    const BushingFiesubHost h = host();
    const bool save = iflag == BUSHING_FIESUB_IFLAG_SAVE;
    if (save ? !(h.serializeIntegers && h.serializeDoubles)
             : !(h.unserializeIntegers && h.unserializeDoubles)) {
        reportError(id, std::string(save ? "SAVE" : "RELOAD") +
                            ": the Adams serialisation utilities are not available, the "
                            "FIELD's state cannot be " +
                            (save ? "saved" : "restored"));
        return;
    }
    try {
        if (save)
            s.instance->saveState({h.serializeIntegers, h.serializeDoubles});
        else
            s.instance->loadState({h.unserializeIntegers, h.unserializeDoubles});
    } catch (const std::exception& e) {
        s.error = e.what();
        reportError(id, s.error);
    }
}

void evaluate(int id, double time, const double* par, int npar, const double* disp,
              const double* velo, int dflag, int iflag, double* field, double* dfddis,
              double* dfdvel) {
    Slot& s = slotFor(id, par, npar);
    if (!s.instance) [[unlikely]] {
        fillNaN(dflag != 0, field, dfddis, dfdvel);
        return;
    }
    if (iflag == BUSHING_FIESUB_IFLAG_SAVE || iflag == BUSHING_FIESUB_IFLAG_RELOAD) [[unlikely]] {
        saveOrReload(id, s, iflag, dflag != 0, field, dfddis, dfdvel);
        return;
    }
    s.instance->evaluate(time, disp, velo, dflag != 0, iflag, field, dfddis, dfdvel);
}

}  // namespace

extern "C" {

BUSHING_FIESUB_API void Fiesub(const struct sAdamsField* fie, double time, double* disp,
                               double* velo, int dflag, int iflag, double* field, double* dfddis,
                               double* dfdvel) {
    evaluate(fie->ID, time, fie->PAR, fie->NPAR, disp, velo, dflag, iflag, field, dfddis, dfdvel);
}

BUSHING_FIESUB_API void fiesub_(const int* id, const double* time, const double* par,
                                const int* npar, const double* disp, const double* velo,
                                const int* dflag, const int* iflag, double* field, double* dfddis,
                                double* dfdvel) {
    evaluate(*id, *time, par, *npar, disp, velo, *dflag, *iflag, field, dfddis, dfdvel);
}

BUSHING_FIESUB_API void FIESUB(const int* id, const double* time, const double* par,
                               const int* npar, const double* disp, const double* velo,
                               const int* dflag, const int* iflag, double* field, double* dfddis,
                               double* dfdvel) {
    evaluate(*id, *time, par, *npar, disp, velo, *dflag, *iflag, field, dfddis, dfdvel);
}

BUSHING_FIESUB_API const char* bushing_fiesub_last_error(int id) {
    std::lock_guard<std::mutex> lock(gMutex);
    auto it = registry().find(id);
    return it == registry().end() ? "" : it->second->error.c_str();
}

BUSHING_FIESUB_API void bushing_fiesub_set_host(const struct BushingFiesubHost* h) {
    std::lock_guard<std::mutex> lock(gMutex);
    gHost = h ? *h : BushingFiesubHost{};
}

BUSHING_FIESUB_API void bushing_fiesub_reset(void) {
    std::lock_guard<std::mutex> lock(gMutex);
    gGeneration.fetch_add(1, std::memory_order_acq_rel);
    registry().clear();
    retired().clear();
}

}  // extern "C"
