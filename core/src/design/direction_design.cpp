#include "bushing/core/design/direction_design.hpp"

#include <cmath>

#include "bushing/core/support/units.hpp"

namespace bushing::core {

std::string_view routineName(Routine r) {
    switch (r) {
        case Routine::Exact:
            return "exact";
        case Routine::QsPhase:
            return "qs-phase";
        case Routine::Kmax:
            return "kmax";
        case Routine::Original:
            return "original";
        case Routine::VariableFrequency:
            return "variable-frequency";
        case Routine::FractionalKelvinVoigt:
            return "fractional-kv";
    }
    return "exact";
}

std::optional<Routine> routineFromName(std::string_view s) {
    for (Routine r : allRoutines())
        if (routineName(r) == s) return r;
    return std::nullopt;
}

std::vector<Routine> allRoutines() {
    return {Routine::Exact,    Routine::QsPhase,           Routine::Kmax,
            Routine::Original, Routine::VariableFrequency, Routine::FractionalKelvinVoigt};
}

std::string_view bushingTypeName(BushingType t) {
    switch (t) {
        case BushingType::Rubber:
            return "rubber";
        case BushingType::Linear:
            return "linear";
        case BushingType::Hydro:
            return "hydro";
    }
    return "rubber";
}

std::optional<BushingType> bushingTypeFromName(std::string_view s) {
    for (BushingType t : {BushingType::Rubber, BushingType::Linear, BushingType::Hydro})
        if (bushingTypeName(t) == s) return t;
    return std::nullopt;
}

std::string_view inputOriginName(InputOrigin o) {
    switch (o) {
        case InputOrigin::Entered:
            return "entered";
        case InputOrigin::ReadOffData:
            return "read-off-data";
        case InputOrigin::Fitted:
            return "fitted";
        case InputOrigin::Assumed:
            return "assumed";
    }
    return "entered";
}

std::optional<InputOrigin> inputOriginFromName(std::string_view s) {
    for (InputOrigin o : {InputOrigin::Entered, InputOrigin::ReadOffData, InputOrigin::Fitted,
                          InputOrigin::Assumed})
        if (inputOriginName(o) == s) return o;
    return std::nullopt;
}

InputOrigin DirectionDesign::originOf(const std::string& key) const {
    const InputProvenance* p = provenanceOf(key);
    return p ? p->origin : InputOrigin::Entered;
}

const InputProvenance* DirectionDesign::provenanceOf(const std::string& key) const {
    const auto it = origins.find(key);
    return it != origins.end() ? &it->second : nullptr;
}

void DirectionDesign::setOrigin(const std::string& key, InputOrigin origin, std::string note) {
    if (origin == InputOrigin::Entered)
        origins.erase(key);
    else
        origins[key] = InputProvenance{origin, std::move(note)};
}

double LinearInputs::dampingNsPerMm() const {
    return byLossAngle ? kNPerMm * std::tan(degToRad(lossAngleDeg)) / hzToRadPerS(frequencyHz)
                       : cNsPerMm;
}

}  // namespace bushing::core
