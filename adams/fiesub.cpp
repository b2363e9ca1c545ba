// The Adams FIELD user subroutine on FieldInstance (state scheme documented in
// field_instance.hpp and the README).
#include "fiesub.h"

#include <cstdio>
#include <cstring>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "field_instance.hpp"

#define BUSHING_API __attribute__((visibility("default")))

namespace {

using bushing::adams::FieldInstance;

struct Slot {
    std::vector<double> par;  // the par-list the instance was built from
    std::optional<FieldInstance> instance;
    std::string error;
};

std::mutex gMutex;
std::unordered_map<int, std::unique_ptr<Slot>>& registry() {
    static std::unordered_map<int, std::unique_ptr<Slot>> r;
    return r;
}
// Per-thread cache of the last slot: the common case needs no lock and no lookup.
// The PAR array of a FIELD does not change during a run; its address and length identify
// it on the fast path, and a different array is compared by content.
thread_local int tCachedId = 0;
thread_local const double* tCachedPar = nullptr;
thread_local int tCachedNpar = -1;
thread_local Slot* tCachedSlot = nullptr;
thread_local unsigned tGeneration = 0;
unsigned gGeneration = 1;

bool samePar(const Slot& s, const double* par, int npar) {
    return static_cast<int>(s.par.size()) == npar &&
           (npar == 0 || std::memcmp(s.par.data(), par, sizeof(double) * npar) == 0);
}

Slot& slotFor(int id, const double* par, int npar) {
    if (tCachedSlot && tCachedId == id && tCachedPar == par && tCachedNpar == npar &&
        tGeneration == gGeneration)
        return *tCachedSlot;
    std::lock_guard<std::mutex> lock(gMutex);
    auto& r = registry();
    auto& slot = r[id];
    if (!slot || !samePar(*slot, par, npar)) {
        slot = std::make_unique<Slot>();
        slot->par.assign(par, par + (npar > 0 ? npar : 0));
        try {
            slot->instance.emplace(par, npar);
        } catch (const std::exception& e) {
            slot->error = "FIELD/" + std::to_string(id) + ": " + e.what();
            std::fprintf(stderr, "bushing_fiesub: %s (the field returns zero force)\n",
                         slot->error.c_str());
        }
    }
    tCachedId = id;
    tCachedPar = par;
    tCachedNpar = npar;
    tCachedSlot = slot.get();
    tGeneration = gGeneration;
    return *slot;
}

void evaluate(int id, double time, const double* par, int npar, const double* disp,
              const double* velo, int dflag, int iflag, double* field, double* dfddis,
              double* dfdvel) {
    Slot& s = slotFor(id, par, npar);
    if (!s.instance) {
        for (int i = 0; i < 6; ++i) field[i] = 0.0;
        if (dflag)
            for (int i = 0; i < 36; ++i) dfddis[i] = dfdvel[i] = 0.0;
        return;
    }
    s.instance->evaluate(time, disp, velo, dflag != 0, iflag, field, dfddis, dfdvel);
}

}  // namespace

extern "C" {

BUSHING_API void Fiesub(const struct sAdamsField* fie, double time, double* disp, double* velo,
                        int dflag, int iflag, double* field, double* dfddis, double* dfdvel) {
    evaluate(fie->ID, time, fie->PAR, fie->NPAR, disp, velo, dflag, iflag, field, dfddis, dfdvel);
}

BUSHING_API void fiesub_(const int* id, const double* time, const double* par, const int* npar,
                         const double* disp, const double* velo, const int* dflag, const int* iflag,
                         double* field, double* dfddis, double* dfdvel) {
    evaluate(*id, *time, par, *npar, disp, velo, *dflag, *iflag, field, dfddis, dfdvel);
}

BUSHING_API void FIESUB(const int* id, const double* time, const double* par, const int* npar,
                        const double* disp, const double* velo, const int* dflag, const int* iflag,
                        double* field, double* dfddis, double* dfdvel) {
    evaluate(*id, *time, par, *npar, disp, velo, *dflag, *iflag, field, dfddis, dfdvel);
}

BUSHING_API const char* bushing_fiesub_last_error(int id) {
    std::lock_guard<std::mutex> lock(gMutex);
    auto it = registry().find(id);
    return it == registry().end() ? "" : it->second->error.c_str();
}

BUSHING_API void bushing_fiesub_reset(void) {
    std::lock_guard<std::mutex> lock(gMutex);
    registry().clear();
    ++gGeneration;
}

}  // extern "C"
