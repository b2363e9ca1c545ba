// The FMU's binary (binaries/linux64/NAME.so, binaries/win64/NAME.dll): the FMI 2.0
// functions on the FIESUB library's own FIELD evaluator (adams/field_instance.hpp), one per
// modelled direction, built in fmi2ExitInitializationMode from the design's inputs (the
// parameters) by the design layer's calibration and the par-list encoder, exactly as the
// FIELD export builds a par-list and the library decodes it.
//
// Co-Simulation. The outputs are a direct feed-through of the inputs at the current
// communication point: reading an output evaluates each direction at (time, inputs) as a
// FIESUB call at that time does (the latest evaluation at a time is pending; a later time
// accepts it; inputs changed at the same time recompute from the accepted state), and
// fmi2DoStep(t, h) evaluates at t with the inputs set for t before it advances to t + h.
// So a host that sets the inputs of each communication point gets the forces of the core's
// simulation of the sampled history, for fixed and varying steps, without rollback.
//
// Model Exchange. The same model (the par-list's, in its units) as differential equations:
// continuous states are the Maxwell branch forces, dF_i/dt = k_i v - (k_i / c_i) F_i, and a
// hydro-bushing's fluid column, y' = yd, m yd' = k_b (x - y) - c yd; the output is the
// model's force at (x, v, states) (Model::stepInPlace with no step: elastic curve, friction,
// branches, fluid branch, parallel damper). Berg's friction memory changes in event mode
// only: one event indicator per direction, its velocity; at each event the committed
// friction state takes the displacement there (bergStep), so a reversal at an extreme of x
// becomes the reference of the branch that follows it, and between events the force is
// bergStep on a copy of the committed state (a pure function of x).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "bushing/core/design/calibration.hpp"
#include "bushing/core/export/par_list.hpp"
#include "bushing/core/model/berg_friction.hpp"
#include "bushing/core/model/model.hpp"
#include "bushing/core/support/issue.hpp"
#include "field_instance.hpp"
#include "fmi2_api.h"
#include "fmu_model.hpp"

namespace {

using bushing::fmu::FmuVariable;
using bushing::fmu::VariableKind;

enum class Phase { Instantiated, Initialisation, Running, Terminated, Failed };

struct Instance {
    std::string name;
    fmi2CallbackLogger logger = nullptr;
    fmi2ComponentEnvironment environment = nullptr;
    bool loggingOn = false;
    fmi2Type type = fmi2CoSimulation;
    bushing::fmu::FmuModel design;  // as exported (fmi2Reset returns to it)
    bushing::fmu::FmuModel model;   // with the parameters the host set
    std::vector<FmuVariable> variables;
    std::map<fmi2ValueReference, std::size_t> byReference;
    std::vector<std::optional<bushing::adams::FieldInstance>> fields;  // per direction
    double disp[6] = {}, velo[6] = {};
    double time = 0.0;
    double field[6] = {};
    bool fieldValid = false;
    Phase phase = Phase::Instantiated;
    // Model Exchange: per direction its model, states and committed friction memory
    struct MeDirection {
        std::optional<bushing::core::Model> model;
        int direction = 0;
        int firstState = 0;
        int branches = 0;  // states laid out at export (>= the model's branch count)
        bool hydro = false;
        bushing::core::BergState friction;
    };
    std::vector<MeDirection> me;
    std::vector<double> states;
    std::vector<double> scratch;  // branch forces written by a step of no length
};

void log(const Instance& in, fmi2Status status, const char* category, const std::string& msg) {
    if (!in.logger) return;
    if (status == fmi2OK && !in.loggingOn) return;
    in.logger(in.environment, in.name.c_str(), status, category, "%s", msg.c_str());
}

fmi2Status fail(Instance& in, const std::string& msg) {
    log(in, fmi2Error, "logStatusError", msg);
    return fmi2Error;
}

// file:///path, file:/path, file://localhost/path (and on Windows file:///C:/path), with
// %XX escapes.
std::string pathOfUri(std::string uri) {
    if (uri.rfind("file://localhost/", 0) == 0)
        uri = uri.substr(16);
    else if (uri.rfind("file:///", 0) == 0)
        uri = uri.substr(7);
    else if (uri.rfind("file:/", 0) == 0)
        uri = uri.substr(5);
#if defined(_WIN32)
    if (uri.size() > 2 && uri[0] == '/' && uri[2] == ':') uri = uri.substr(1);
#endif
    std::string out;
    for (std::size_t i = 0; i < uri.size(); ++i) {
        if (uri[i] == '%' && i + 2 < uri.size()) {
            out += static_cast<char>(std::stoi(uri.substr(i + 1, 2), nullptr, 16));
            i += 2;
        } else {
            out += uri[i];
        }
    }
    return out;
}

void reindex(Instance& in) {
    in.variables = bushing::fmu::fmuVariables(in.model);
    in.byReference.clear();
    for (std::size_t i = 0; i < in.variables.size(); ++i)
        in.byReference[in.variables[i].valueReference] = i;
}

const FmuVariable* variable(const Instance& in, fmi2ValueReference vr) {
    const auto it = in.byReference.find(vr);
    return it == in.byReference.end() ? nullptr : &in.variables[it->second];
}

// Each direction evaluated at (time, inputs), as one FIESUB call with iflag 0.
void evaluate(Instance& in) {
    if (in.fieldValid) return;
    for (auto& f : in.fields) {
        if (!f) continue;
        double out[6] = {}, dfd[36], dfv[36];
        f->evaluate(in.time, in.disp, in.velo, false, 0, out, dfd, dfv);
        in.field[f->direction()] = out[f->direction()];
    }
    in.fieldValid = true;
}

fmi2Status calibrateAll(Instance& in) {
    in.fields.clear();
    for (const auto& [dir, dd] : in.model.directions) {
        const bushing::core::CalibrationResult c = bushing::core::calibrate(dd);
        if (!c.ok()) {
            std::string msg;
            for (const auto& issue : c.issues)
                if (issue.severity == bushing::core::Severity::Error)
                    msg += (msg.empty() ? "" : "; ") +
                           std::string(bushing::core::directionName(dir)) + ": " +
                           bushing::core::formatIssue(issue);
            return fail(in, "the parameters are not a valid design: " + msg);
        }
        try {
            const std::vector<double> par = bushing::core::encodeParList(
                c.parameters, dd.routine, dir, in.model.units, dd.type);
            in.fields.emplace_back(std::in_place, par.data(), static_cast<int>(par.size()));
        } catch (const std::exception& e) {
            return fail(in, std::string(bushing::core::directionName(dir)) + ": " + e.what());
        }
    }
    in.fieldValid = false;
    return fmi2OK;
}

Instance* instance(fmi2Component c) {
    return static_cast<Instance*>(c);
}

// Model Exchange: the force of direction k (the model's sign) at (x, v, states).
double meForce(Instance& in, const Instance::MeDirection& k) {
    const bushing::core::Model& m = *k.model;
    bushing::core::BergState friction = k.friction;  // a copy: memory changes at events only
    bushing::core::ExtraState extra;
    if (k.hydro) {
        extra.hydroYMm = in.states[static_cast<std::size_t>(k.firstState + k.branches)];
        extra.hydroYdMmPerS = in.states[static_cast<std::size_t>(k.firstState + k.branches + 1)];
    }
    const double x = in.disp[k.direction], v = in.velo[k.direction];
    if (in.scratch.size() < m.branchCount()) in.scratch.resize(m.branchCount());
    return m.stepInPlace(friction, in.states.data() + k.firstState, in.scratch.data(), extra, x, x,
                         v, nullptr, nullptr);
}

void meDerivatives(const Instance& in, double* der) {
    for (const auto& k : in.me) {
        const auto& p = k.model->parameters();
        const double x = in.disp[k.direction], v = in.velo[k.direction];
        const double* s = in.states.data() + k.firstState;
        double* d = der + k.firstState;
        for (int i = 0; i < k.branches; ++i) {
            if (static_cast<std::size_t>(i) >= p.viscous.branches.size()) {
                d[i] = 0.0;  // a state the calibration did not need
                continue;
            }
            const auto& b = p.viscous.branches[static_cast<std::size_t>(i)];
            d[i] = b.kNPerMm * v - (b.kNPerMm / b.cNsPerMm) * s[i];
        }
        if (k.hydro) {
            const double y = s[k.branches], yd = s[k.branches + 1];
            d[k.branches] = yd;
            d[k.branches + 1] = (p.hydro.kBulgeNPerMm * (x - y) - p.hydro.dampingNsPerMm * yd) /
                                p.hydro.massNs2PerMm;
        }
    }
}

// The states relaxed at the inputs' displacement (Model::relaxAt), as the FIESUB library
// starts a FIELD: branches at zero force, the fluid column at rest at y = x, friction
// virgin with its reference there.
fmi2Status meInitialise(Instance& in) {
    in.me.clear();
    in.states.assign(static_cast<std::size_t>(in.model.stateCount()), 0.0);
    int first = 0;
    for (std::size_t i = 0; i < in.fields.size(); ++i) {
        Instance::MeDirection k;
        k.model.emplace(in.fields[i]->modelUnitParameters());
        k.direction = in.fields[i]->direction();
        k.firstState = first;
        k.branches = in.model.states[i].branches;
        k.hydro = in.model.states[i].hydro;
        first += k.branches + (k.hydro ? 2 : 0);
        if (k.model->branchCount() > static_cast<std::size_t>(k.branches) ||
            k.model->hasHydro() != k.hydro)
            return fail(in,
                        std::string(bushing::core::directionName(in.model.directions[i].first)) +
                            ": the parameters need " + std::to_string(k.model->branchCount()) +
                            " Maxwell branches, the FMU was written with " +
                            std::to_string(k.branches) + " (export it again)");
        std::vector<double> branches(k.model->branchCount());
        bushing::core::ExtraState extra;
        k.model->relaxAt(in.disp[k.direction], k.friction, branches.data(), extra);
        std::copy(branches.begin(), branches.end(), in.states.begin() + k.firstState);
        if (k.hydro) {
            in.states[static_cast<std::size_t>(k.firstState + k.branches)] = extra.hydroYMm;
            in.states[static_cast<std::size_t>(k.firstState + k.branches + 1)] =
                extra.hydroYdMmPerS;
        }
        in.me.push_back(std::move(k));
    }
    return fmi2OK;
}

}  // namespace

extern "C" {

FMI2_EXPORT const char* fmi2GetTypesPlatform(void) {
    return fmi2TypesPlatform;
}
FMI2_EXPORT const char* fmi2GetVersion(void) {
    return fmi2Version;
}

FMI2_EXPORT fmi2Status fmi2SetDebugLogging(fmi2Component c, fmi2Boolean loggingOn, size_t,
                                           const fmi2String[]) {
    instance(c)->loggingOn = loggingOn != fmi2False;
    return fmi2OK;
}

FMI2_EXPORT fmi2Component fmi2Instantiate(fmi2String instanceName, fmi2Type fmuType,
                                          fmi2String fmuGUID, fmi2String fmuResourceLocation,
                                          const fmi2CallbackFunctions* functions, fmi2Boolean,
                                          fmi2Boolean loggingOn) {
    auto in = std::make_unique<Instance>();
    in->name = instanceName ? instanceName : "";
    if (functions) {
        in->logger = functions->logger;
        in->environment = functions->componentEnvironment;
    }
    in->loggingOn = loggingOn != fmi2False;
    in->type = fmuType;
    if (!fmuResourceLocation || !fmuGUID) {
        fail(*in, "fmi2Instantiate: no resource location or GUID");
        return nullptr;
    }
    const std::string path = pathOfUri(fmuResourceLocation) + "/model.txt";
    std::ifstream file(path, std::ios::binary);
    std::stringstream text;
    text << file.rdbuf();
    if (!file) {
        fail(*in, "cannot read " + path + " (the FMU's resources)");
        return nullptr;
    }
    if (bushing::fmu::fmuGuid(text.str()) != fmuGUID) {
        fail(*in, std::string("GUID ") + fmuGUID + " is not this FMU's (" +
                      bushing::fmu::fmuGuid(text.str()) + ")");
        return nullptr;
    }
    try {
        in->design = bushing::fmu::parseModelResource(text.str());
    } catch (const std::exception& e) {
        fail(*in, e.what());
        return nullptr;
    }
    in->model = in->design;
    reindex(*in);
    return in.release();
}

FMI2_EXPORT void fmi2FreeInstance(fmi2Component c) {
    delete instance(c);
}

FMI2_EXPORT fmi2Status fmi2SetupExperiment(fmi2Component c, fmi2Boolean, fmi2Real,
                                           fmi2Real startTime, fmi2Boolean, fmi2Real) {
    instance(c)->time = startTime;
    return fmi2OK;
}

FMI2_EXPORT fmi2Status fmi2EnterInitializationMode(fmi2Component c) {
    instance(c)->phase = Phase::Initialisation;
    return fmi2OK;
}

FMI2_EXPORT fmi2Status fmi2ExitInitializationMode(fmi2Component c) {
    Instance& in = *instance(c);
    fmi2Status s = calibrateAll(in);
    if (s == fmi2OK && in.type == fmi2ModelExchange) s = meInitialise(in);
    in.phase = s == fmi2OK ? Phase::Running : Phase::Failed;
    return s;
}

FMI2_EXPORT fmi2Status fmi2Terminate(fmi2Component c) {
    instance(c)->phase = Phase::Terminated;
    return fmi2OK;
}

FMI2_EXPORT fmi2Status fmi2Reset(fmi2Component c) {
    Instance& in = *instance(c);
    in.model = in.design;
    in.fields.clear();
    std::fill(std::begin(in.disp), std::end(in.disp), 0.0);
    std::fill(std::begin(in.velo), std::end(in.velo), 0.0);
    in.time = 0.0;
    in.fieldValid = false;
    in.phase = Phase::Instantiated;
    return fmi2OK;
}

FMI2_EXPORT fmi2Status fmi2GetReal(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                                   fmi2Real value[]) {
    Instance& in = *instance(c);
    for (size_t k = 0; k < nvr; ++k) {
        const FmuVariable* v = variable(in, vr[k]);
        if (!v || v->integer)
            return fail(in, "fmi2GetReal: no Real variable " + std::to_string(vr[k]));
        switch (v->kind) {
            case VariableKind::Displacement:
                value[k] = in.disp[v->direction];
                break;
            case VariableKind::Velocity:
                value[k] = in.velo[v->direction];
                break;
            case VariableKind::Force:
                if (in.phase != Phase::Running) {
                    value[k] = 0.0;  // before initialisation ends there is no model yet
                    break;
                }
                if (in.type == fmi2ModelExchange) {
                    value[k] = -meForce(in, in.me[v->designDirection]);  // restoring
                    break;
                }
                evaluate(in);
                value[k] = in.field[v->direction];
                break;
            case VariableKind::Parameter:
                value[k] = v->input->get(in.model.directions[v->designDirection].second);
                break;
            case VariableKind::State:
                value[k] = static_cast<std::size_t>(v->state) < in.states.size()
                               ? in.states[static_cast<std::size_t>(v->state)]
                               : 0.0;
                break;
            case VariableKind::Derivative: {
                if (in.states.empty()) {
                    value[k] = 0.0;
                    break;
                }
                std::vector<double> der(in.states.size());
                meDerivatives(in, der.data());
                value[k] = der[static_cast<std::size_t>(v->state)];
                break;
            }
        }
    }
    return fmi2OK;
}

FMI2_EXPORT fmi2Status fmi2GetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                                      fmi2Integer value[]) {
    Instance& in = *instance(c);
    for (size_t k = 0; k < nvr; ++k) {
        const FmuVariable* v = variable(in, vr[k]);
        if (!v || !v->integer)
            return fail(in, "fmi2GetInteger: no Integer variable " + std::to_string(vr[k]));
        value[k] =
            static_cast<fmi2Integer>(v->input->get(in.model.directions[v->designDirection].second));
    }
    return fmi2OK;
}

FMI2_EXPORT fmi2Status fmi2GetBoolean(fmi2Component c, const fmi2ValueReference[], size_t nvr,
                                      fmi2Boolean[]) {
    return nvr == 0 ? fmi2OK : fail(*instance(c), "fmi2GetBoolean: the FMU has no Boolean");
}
FMI2_EXPORT fmi2Status fmi2GetString(fmi2Component c, const fmi2ValueReference[], size_t nvr,
                                     fmi2String[]) {
    return nvr == 0 ? fmi2OK : fail(*instance(c), "fmi2GetString: the FMU has no String");
}

namespace {
// A parameter: fixed, so only before initialisation ends.
fmi2Status setParameter(Instance& in, const FmuVariable& v, double value) {
    if (in.phase != Phase::Instantiated && in.phase != Phase::Initialisation)
        return fail(in, v.name + " is fixed after initialisation");
    v.input->set(in.model.directions[v.designDirection].second, value);
    return fmi2OK;
}
}  // namespace

FMI2_EXPORT fmi2Status fmi2SetReal(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                                   const fmi2Real value[]) {
    Instance& in = *instance(c);
    for (size_t k = 0; k < nvr; ++k) {
        const FmuVariable* v = variable(in, vr[k]);
        if (!v || v->integer)
            return fail(in, "fmi2SetReal: no Real variable " + std::to_string(vr[k]));
        switch (v->kind) {
            case VariableKind::Displacement:
                in.disp[v->direction] = value[k];
                in.fieldValid = false;
                break;
            case VariableKind::Velocity:
                in.velo[v->direction] = value[k];
                in.fieldValid = false;
                break;
            case VariableKind::Force:
                return fail(in, "fmi2SetReal: " + v->name + " is an output");
            case VariableKind::State:
            case VariableKind::Derivative:
                return fail(
                    in, "fmi2SetReal: " + v->name + " is local (states: fmi2SetContinuousStates)");
            case VariableKind::Parameter:
                if (setParameter(in, *v, value[k]) != fmi2OK) return fmi2Error;
                break;
        }
    }
    return fmi2OK;
}

FMI2_EXPORT fmi2Status fmi2SetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                                      const fmi2Integer value[]) {
    Instance& in = *instance(c);
    for (size_t k = 0; k < nvr; ++k) {
        const FmuVariable* v = variable(in, vr[k]);
        if (!v || !v->integer)
            return fail(in, "fmi2SetInteger: no Integer variable " + std::to_string(vr[k]));
        if (setParameter(in, *v, value[k]) != fmi2OK) return fmi2Error;
    }
    return fmi2OK;
}

FMI2_EXPORT fmi2Status fmi2SetBoolean(fmi2Component c, const fmi2ValueReference[], size_t nvr,
                                      const fmi2Boolean[]) {
    return nvr == 0 ? fmi2OK : fail(*instance(c), "fmi2SetBoolean: the FMU has no Boolean");
}
FMI2_EXPORT fmi2Status fmi2SetString(fmi2Component c, const fmi2ValueReference[], size_t nvr,
                                     const fmi2String[]) {
    return nvr == 0 ? fmi2OK : fail(*instance(c), "fmi2SetString: the FMU has no String");
}

// canGetAndSetFMUstate, canSerializeFMUstate, providesDirectionalDerivative: false
FMI2_EXPORT fmi2Status fmi2GetFMUstate(fmi2Component c, fmi2FMUstate*) {
    return fail(*instance(c), "fmi2GetFMUstate is not supported");
}
FMI2_EXPORT fmi2Status fmi2SetFMUstate(fmi2Component c, fmi2FMUstate) {
    return fail(*instance(c), "fmi2SetFMUstate is not supported");
}
FMI2_EXPORT fmi2Status fmi2FreeFMUstate(fmi2Component c, fmi2FMUstate*) {
    return fail(*instance(c), "fmi2FreeFMUstate is not supported");
}
FMI2_EXPORT fmi2Status fmi2SerializedFMUstateSize(fmi2Component c, fmi2FMUstate, size_t*) {
    return fail(*instance(c), "fmi2SerializedFMUstateSize is not supported");
}
FMI2_EXPORT fmi2Status fmi2SerializeFMUstate(fmi2Component c, fmi2FMUstate, fmi2Byte[], size_t) {
    return fail(*instance(c), "fmi2SerializeFMUstate is not supported");
}
FMI2_EXPORT fmi2Status fmi2DeSerializeFMUstate(fmi2Component c, const fmi2Byte[], size_t,
                                               fmi2FMUstate*) {
    return fail(*instance(c), "fmi2DeSerializeFMUstate is not supported");
}
FMI2_EXPORT fmi2Status fmi2GetDirectionalDerivative(fmi2Component c, const fmi2ValueReference[],
                                                    size_t, const fmi2ValueReference[], size_t,
                                                    const fmi2Real[], fmi2Real[]) {
    return fail(*instance(c), "fmi2GetDirectionalDerivative is not supported");
}

// ---- Model Exchange ----
FMI2_EXPORT fmi2Status fmi2EnterEventMode(fmi2Component) {
    return fmi2OK;
}

FMI2_EXPORT fmi2Status fmi2NewDiscreteStates(fmi2Component c, fmi2EventInfo* info) {
    Instance& in = *instance(c);
    // the friction memory takes the displacement of the event (a velocity zero)
    for (auto& k : in.me)
        bushing::core::bergStep(k.model->parameters().friction, k.friction, in.disp[k.direction]);
    info->newDiscreteStatesNeeded = fmi2False;
    info->terminateSimulation = fmi2False;
    info->nominalsOfContinuousStatesChanged = fmi2False;
    info->valuesOfContinuousStatesChanged = fmi2False;
    info->nextEventTimeDefined = fmi2False;
    info->nextEventTime = 0.0;
    return fmi2OK;
}

FMI2_EXPORT fmi2Status fmi2EnterContinuousTimeMode(fmi2Component) {
    return fmi2OK;
}

FMI2_EXPORT fmi2Status fmi2CompletedIntegratorStep(fmi2Component, fmi2Boolean,
                                                   fmi2Boolean* enterEventMode,
                                                   fmi2Boolean* terminateSimulation) {
    *enterEventMode = fmi2False;
    *terminateSimulation = fmi2False;
    return fmi2OK;
}

FMI2_EXPORT fmi2Status fmi2SetTime(fmi2Component c, fmi2Real time) {
    instance(c)->time = time;
    return fmi2OK;
}

FMI2_EXPORT fmi2Status fmi2SetContinuousStates(fmi2Component c, const fmi2Real x[], size_t nx) {
    Instance& in = *instance(c);
    if (nx != in.states.size())
        return fail(in, "fmi2SetContinuousStates: " + std::to_string(nx) + " states, the FMU has " +
                            std::to_string(in.states.size()));
    std::copy(x, x + nx, in.states.begin());
    return fmi2OK;
}

FMI2_EXPORT fmi2Status fmi2GetContinuousStates(fmi2Component c, fmi2Real x[], size_t nx) {
    Instance& in = *instance(c);
    if (nx != in.states.size())
        return fail(in, "fmi2GetContinuousStates: " + std::to_string(nx) + " states, the FMU has " +
                            std::to_string(in.states.size()));
    std::copy(in.states.begin(), in.states.end(), x);
    return fmi2OK;
}

FMI2_EXPORT fmi2Status fmi2GetDerivatives(fmi2Component c, fmi2Real derivatives[], size_t nx) {
    Instance& in = *instance(c);
    if (nx != in.states.size())
        return fail(in, "fmi2GetDerivatives: " + std::to_string(nx) + " states, the FMU has " +
                            std::to_string(in.states.size()));
    meDerivatives(in, derivatives);
    return fmi2OK;
}

FMI2_EXPORT fmi2Status fmi2GetEventIndicators(fmi2Component c, fmi2Real z[], size_t ni) {
    Instance& in = *instance(c);
    if (ni != in.model.directions.size())
        return fail(in, "fmi2GetEventIndicators: " + std::to_string(ni) +
                            " indicators, the FMU has " +
                            std::to_string(in.model.directions.size()));
    for (std::size_t i = 0; i < ni; ++i)
        z[i] = in.velo[bushing::core::directionIndex(in.model.directions[i].first)];
    return fmi2OK;
}

FMI2_EXPORT fmi2Status fmi2GetNominalsOfContinuousStates(fmi2Component c, fmi2Real nominal[],
                                                         size_t nx) {
    Instance& in = *instance(c);
    if (nx != in.states.size()) return fail(in, "fmi2GetNominalsOfContinuousStates: wrong count");
    std::fill(nominal, nominal + nx, 1.0);
    return fmi2OK;
}

// ---- Co-Simulation ----
FMI2_EXPORT fmi2Status fmi2SetRealInputDerivatives(fmi2Component c, const fmi2ValueReference[],
                                                   size_t nvr, const fmi2Integer[],
                                                   const fmi2Real[]) {
    // canInterpolateInputs is false: a host does not call it
    return nvr == 0 ? fmi2OK : fail(*instance(c), "fmi2SetRealInputDerivatives is not supported");
}
FMI2_EXPORT fmi2Status fmi2GetRealOutputDerivatives(fmi2Component c, const fmi2ValueReference[],
                                                    size_t nvr, const fmi2Integer[], fmi2Real[]) {
    return nvr == 0 ? fmi2OK : fail(*instance(c), "fmi2GetRealOutputDerivatives is not supported");
}

FMI2_EXPORT fmi2Status fmi2DoStep(fmi2Component c, fmi2Real currentCommunicationPoint,
                                  fmi2Real communicationStepSize, fmi2Boolean) {
    Instance& in = *instance(c);
    if (in.phase != Phase::Running) return fail(in, "fmi2DoStep outside the step mode");
    if (!(communicationStepSize > 0.0))
        return fail(in, "fmi2DoStep: the step size must be positive");
    in.time = currentCommunicationPoint;
    evaluate(in);  // the state at the communication point, from its inputs
    in.time = currentCommunicationPoint + communicationStepSize;
    in.fieldValid = false;
    return fmi2OK;
}

FMI2_EXPORT fmi2Status fmi2CancelStep(fmi2Component c) {
    return fail(*instance(c), "fmi2CancelStep: the FMU does not step asynchronously");
}
FMI2_EXPORT fmi2Status fmi2GetStatus(fmi2Component c, const fmi2StatusKind, fmi2Status*) {
    return fail(*instance(c), "fmi2GetStatus: the FMU does not step asynchronously");
}
FMI2_EXPORT fmi2Status fmi2GetRealStatus(fmi2Component c, const fmi2StatusKind s, fmi2Real* value) {
    if (s != fmi2LastSuccessfulTime)
        return fail(*instance(c), "fmi2GetRealStatus: only fmi2LastSuccessfulTime");
    *value = instance(c)->time;
    return fmi2OK;
}
FMI2_EXPORT fmi2Status fmi2GetIntegerStatus(fmi2Component c, const fmi2StatusKind, fmi2Integer*) {
    return fail(*instance(c), "fmi2GetIntegerStatus: no such status");
}
FMI2_EXPORT fmi2Status fmi2GetBooleanStatus(fmi2Component c, const fmi2StatusKind s,
                                            fmi2Boolean* value) {
    if (s != fmi2Terminated) return fail(*instance(c), "fmi2GetBooleanStatus: only fmi2Terminated");
    *value = fmi2False;
    return fmi2OK;
}
FMI2_EXPORT fmi2Status fmi2GetStringStatus(fmi2Component c, const fmi2StatusKind, fmi2String*) {
    return fail(*instance(c), "fmi2GetStringStatus: no such status");
}

}  // extern "C"
