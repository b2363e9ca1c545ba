#include "fmu_model.hpp"

#include <cstdint>
#include <cstdio>
#include <sstream>

#include "bushing/core/support/errors.hpp"

namespace bushing::fmu {

using core::Direction;
using core::InputError;

namespace {

const char* const kAxis[3] = {"x", "y", "z"};

std::string lengthUnit(bool rotational, core::UnitSystem u) {
    return rotational ? "rad" : u == core::UnitSystem::MNS ? "m" : "mm";
}
std::string forceUnit(bool rotational, core::UnitSystem u) {
    return rotational ? (u == core::UnitSystem::MNS ? "N.m" : "N.mm") : "N";
}

std::string number17(double v) {
    char b[40];
    std::snprintf(b, sizeof b, "%.17g", v);
    return b;
}

}  // namespace

std::string displacementName(int d) {
    return (d < 3 ? "d" : "a") + std::string(kAxis[d % 3]);
}
std::string velocityName(int d) {
    return (d < 3 ? "v" : "w") + std::string(kAxis[d % 3]);
}
std::string forceName(int d) {
    return (d < 3 ? "F" : "T") + std::string(kAxis[d % 3]);
}

bool FmuModel::modelExchange() const {
    for (const auto& [dir, dd] : directions)
        if (dd.type == core::BushingType::Rubber && dd.routine == core::Routine::VariableFrequency)
            return false;
    return true;
}

int FmuModel::stateCount() const {
    int n = 0;
    for (const DirectionStates& s : states) n += s.branches + (s.hydro ? 2 : 0);
    return n;
}

std::vector<FmuVariable> fmuVariables(const FmuModel& m) {
    std::vector<FmuVariable> v;
    for (std::size_t i = 0; i < m.directions.size(); ++i) {
        const int d = core::directionIndex(m.directions[i].first);
        const bool rot = d >= 3;
        const std::string L = lengthUnit(rot, m.units);
        const std::string axis = kAxis[d % 3];
        v.push_back({kDisplacementVr + static_cast<unsigned>(d), displacementName(d),
                     VariableKind::Displacement, false, L, 0.0,
                     rot ? "rotation of I relative to J about J's " + axis + " axis"
                         : "displacement of I relative to J along J's " + axis + " axis",
                     d, i, nullptr});
        v.push_back({kVelocityVr + static_cast<unsigned>(d), velocityName(d),
                     VariableKind::Velocity, false, L + "/s", 0.0,
                     "time derivative of " + displacementName(d), d, i, nullptr});
        v.push_back({kForceVr + static_cast<unsigned>(d), forceName(d), VariableKind::Force, false,
                     forceUnit(rot, m.units), 0.0,
                     std::string(rot ? "torque" : "force") + " on I about/along J's " + axis +
                         " axis (restoring: opposes " + displacementName(d) + ")",
                     d, i, nullptr});
    }
    unsigned vr = kFirstParameterVr;
    for (std::size_t i = 0; i < m.directions.size(); ++i) {
        const auto& [dir, dd] = m.directions[i];
        const int d = core::directionIndex(dir);
        for (const core::InputDef& in : core::designInputs()) {
            if (!core::inputUsed(dd, in) || in.count != nullptr) continue;
            v.push_back({vr++, std::string(core::directionName(dir)) + "." + std::string(in.key),
                         VariableKind::Parameter, false, core::unitLabel(in.unit, d >= 3),
                         in.get(dd), in.label(), d, i, &in});
        }
    }
    if (!m.modelExchange()) return v;
    int k = 0;
    for (std::size_t i = 0; i < m.directions.size() && i < m.states.size(); ++i) {
        const int d = core::directionIndex(m.directions[i].first);
        const bool rot = d >= 3;
        const std::string prefix = core::directionName(m.directions[i].first);
        auto add = [&](const std::string& name, const std::string& unit, const std::string& what) {
            v.push_back({kFirstStateVr + static_cast<unsigned>(k), name, VariableKind::State, false,
                         unit, 0.0, what, d, i, nullptr, k});
            v.push_back({kFirstDerivativeVr + static_cast<unsigned>(k), "der(" + name + ")",
                         VariableKind::Derivative, false, unit + "/s", 0.0,
                         "time derivative of " + name, d, i, nullptr, k});
            ++k;
        };
        for (int b = 0; b < m.states[i].branches; ++b)
            add(prefix + ".branch[" + std::to_string(b + 1) + "]", forceUnit(rot, m.units),
                "force of Maxwell branch " + std::to_string(b + 1));
        if (m.states[i].hydro) {
            const std::string L = lengthUnit(rot, m.units);
            add(prefix + ".hydro.y", L, "fluid column displacement");
            add(prefix + ".hydro.yd", L + "/s", "fluid column velocity");
        }
    }
    return v;
}

std::string modelResourceText(const FmuModel& m) {
    std::ostringstream o;
    // format 2: an elastic curve of another kind than the symmetric polynomial (its kind
    // and a table's points); a model without one is written as format 1, as before
    bool kinds = false;
    for (const auto& [dir, dd] : m.directions)
        kinds = kinds || dd.elastic.kind != core::ElasticKind::Polynomial;
    o << "bushing-fmu-model " << (kinds ? 2 : 1) << "\n";
    o << "units " << core::unitSystemName(m.units) << "\n";
    for (std::size_t i = 0; i < m.directions.size(); ++i) {
        const auto& [dir, dd] = m.directions[i];
        o << "direction " << core::directionName(dir) << " " << core::bushingTypeName(dd.type)
          << " " << core::routineName(dd.routine) << " "
          << (dd.linear.byLossAngle ? "by-loss-angle" : "by-damping") << "\n";
        const DirectionStates st = i < m.states.size() ? m.states[i] : DirectionStates{};
        o << "states " << st.branches << " " << (st.hydro ? 1 : 0) << "\n";
        for (const core::InputDef& in : core::designInputs())
            o << "input " << in.key << " " << number17(in.get(dd)) << "\n";
        if (dd.elastic.kind != core::ElasticKind::Polynomial)
            o << "elastic-kind " << core::elasticKindName(dd.elastic.kind) << "\n";
        if (dd.elastic.kind == core::ElasticKind::Table)
            for (const core::ElasticPoint& t : dd.elastic.table)
                o << "elastic-point " << number17(t.deflectionMm) << " " << number17(t.forceN)
                  << "\n";
    }
    o << "end\n";
    return o.str();
}

FmuModel parseModelResource(const std::string& text) {
    std::istringstream in(text);
    std::string word, value;
    int format = 0;
    auto bad = [](const std::string& what) {
        return InputError("resources/model.txt", 0, 0, "", what);
    };
    if (!(in >> word >> format) || word != "bushing-fmu-model" || (format != 1 && format != 2))
        throw bad("not a model resource of format 1 or 2");
    FmuModel m;
    core::DirectionDesign* current = nullptr;
    while (in >> word) {
        if (word == "end") {
            if (m.directions.empty()) throw bad("no direction");
            return m;
        }
        if (word == "units") {
            in >> value;
            const auto u = core::unitSystemFromName(value);
            if (!u) throw bad("unknown units " + value);
            m.units = *u;
        } else if (word == "direction") {
            std::string name, type, routine, damping;
            in >> name >> type >> routine >> damping;
            const auto dir = core::directionFromName(name);
            const auto t = core::bushingTypeFromName(type);
            const auto r = core::routineFromName(routine);
            if (!dir || !t || !r) throw bad("bad direction line for " + name);
            core::DirectionDesign dd;
            dd.type = *t;
            dd.routine = *r;
            dd.linear.byLossAngle = damping == "by-loss-angle";
            m.directions.emplace_back(*dir, dd);
            m.states.emplace_back();
            current = &m.directions.back().second;
        } else if (word == "states") {
            int branches = -1, hydro = -1;
            in >> branches >> hydro;
            if (!current || branches < 0 || branches > 1000 || (hydro != 0 && hydro != 1))
                throw bad("bad states line");
            m.states.back() = {branches, hydro == 1};
        } else if (word == "input") {
            std::string key;
            in >> key >> value;
            const core::InputDef* def = core::findInput(key);
            if (!current || !def) throw bad("input " + key + " out of place or unknown");
            def->set(*current, std::strtod(value.c_str(), nullptr));
        } else if (word == "elastic-kind" && format == 2) {
            in >> value;
            const auto kind = core::elasticKindFromName(value);
            if (!current || !kind) throw bad("bad elastic-kind line '" + value + "'");
            current->elastic.kind = *kind;
        } else if (word == "elastic-point" && format == 2) {
            std::string xv, fv;
            in >> xv >> fv;
            if (!current || fv.empty()) throw bad("bad elastic-point line");
            current->elastic.table.push_back(
                {std::strtod(xv.c_str(), nullptr), std::strtod(fv.c_str(), nullptr)});
        } else {
            throw bad("unexpected '" + word + "'");
        }
    }
    throw bad("no end line");
}

std::string fmuGuid(const std::string& modelResource) {
    // two FNV-1a 64-bit hashes (different offsets): 128 bits
    std::uint64_t a = 0xcbf29ce484222325ull, b = 0x84222325cbf29ce4ull;
    for (unsigned char c : modelResource) {
        a = (a ^ c) * 0x100000001b3ull;
        b = (b ^ c) * 0x100000001b3ull;
    }
    char s[40];
    std::snprintf(s, sizeof s, "{%08x-%04x-%04x-%04x-%012llx}", static_cast<unsigned>(a >> 32),
                  static_cast<unsigned>((a >> 16) & 0xffff), static_cast<unsigned>(a & 0xffff),
                  static_cast<unsigned>(b >> 48),
                  static_cast<unsigned long long>(b & 0xffffffffffffull));
    return s;
}

}  // namespace bushing::fmu
