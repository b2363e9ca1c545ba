#include "bushing/fmu/fmu_export.hpp"

#include <tinyxml2.h>
#include <zip.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>

#include "bushing/core/design/calibration.hpp"
#include "bushing/core/export/datasheet.hpp"  // derivedParameters
#include "bushing/core/support/errors.hpp"
#include "bushing/core/support/issue.hpp"
#include "bushing/core/support/number_format.hpp"
#include "fmu_model.hpp"

namespace bushing::fmu {

using core::InputError;

std::string FmuOptions::defaultLinux64Binary() {
    return BUSHING_FMU_LINUX64_BINARY;
}

std::string FmuOptions::defaultWin64Binary() {
#if defined(BUSHING_FMU_WIN64_BINARY)
    return BUSHING_FMU_WIN64_BINARY;
#else
    return {};
#endif
}

namespace {

FmuModel modelOf(const core::Design& d, core::UnitSystem units) {
    FmuModel m;
    m.units = units;
    m.directions = core::modelledDirections(d);
    if (m.directions.empty())
        throw InputError("", 0, 0, "directions", "no direction is modelled: nothing to export");
    std::string errors;
    for (const auto& [dir, dd] : m.directions)
        for (const auto& issue : core::calibrate(dd).issues)
            if (issue.severity == core::Severity::Error)
                errors += (errors.empty() ? "" : "; ") + std::string("directions.") +
                          core::directionName(dir) + ": " + core::formatIssue(issue);
    if (!errors.empty())
        throw InputError("", 0, 0, "", "the design has errors, no FMU written: " + errors);
    // the states of the model the binary runs: the par-list's, as the library decodes it
    // (a fractional law becomes its Maxwell realisation there)
    for (const auto& [dir, dd] : m.directions) {
        const std::vector<double> par =
            core::encodeParList(core::calibrate(dd).parameters, dd.routine, dir, units, dd.type);
        const core::ModelParameters p =
            core::decodeParList(par.data(), static_cast<int>(par.size())).modelUnits.values;
        m.states.push_back(
            {static_cast<int>(p.viscous.branches.size()), p.hydro.kBulgeNPerMm > 0.0});
    }
    return m;
}

std::string nowIso8601() {
    const std::time_t t = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
    std::tm tm{};
    gmtime_r(&t, &tm);
    char b[32];
    std::strftime(b, sizeof b, "%Y-%m-%dT%H:%M:%SZ", &tm);
    return b;
}

// The SI units the FMU uses, with their base units (FMI 2.0 section 2.2.2): exponents of
// kg, m, s, rad and the factor to the base unit. Design-unit labels of the parameters not
// in this table are declared by name only.
struct BaseUnit {
    int kg, m, s, rad;
    double factor;
};
const std::map<std::string, BaseUnit>& baseUnits() {
    static const std::map<std::string, BaseUnit> u = {
        {"m", {0, 1, 0, 0, 1.0}},      {"mm", {0, 1, 0, 0, 1e-3}},
        {"rad", {0, 0, 0, 1, 1.0}},    {"deg", {0, 0, 0, 1, 0.017453292519943295}},
        {"m/s", {0, 1, -1, 0, 1.0}},   {"mm/s", {0, 1, -1, 0, 1e-3}},
        {"rad/s", {0, 0, -1, 1, 1.0}}, {"N", {1, 1, -2, 0, 1.0}},
        {"N.m", {1, 2, -2, 0, 1.0}},   {"N.mm", {1, 2, -2, 0, 1e-3}},
        {"Hz", {0, 0, -1, 0, 1.0}},    {"N/mm", {1, 0, -2, 0, 1e3}},
        {"N*mm", {1, 2, -2, 0, 1e-3}},
    };
    return u;
}

std::string num(double v) {
    return core::formatNumber(v);
}

std::string indexList(const std::vector<std::size_t>& v) {
    std::string s;
    for (std::size_t i : v) s += (s.empty() ? "" : " ") + std::to_string(i);
    return s;
}

std::string toString(tinyxml2::XMLDocument& doc) {
    tinyxml2::XMLPrinter p;
    doc.Print(&p);
    return std::string(p.CStr(), static_cast<std::size_t>(p.CStrSize() - 1));
}

std::string identifierOf(const std::string& path) {
    std::string s = std::filesystem::path(path).stem().string();
    for (char& c : s)
        if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_')) c = '_';
    if (s.empty() || std::isdigit(static_cast<unsigned char>(s[0]))) s = "_" + s;
    return s;
}

// A derived-parameter line as plain text ("K<sub>qs</sub>" -> "K_qs").
std::string plain(std::string s) {
    for (const auto& [from, to] : {std::pair<std::string, std::string>{"<sub>", "_"},
                                   {"</sub>", ""},
                                   {"<sup>", "^"},
                                   {"</sup>", ""}})
        for (std::size_t at; (at = s.find(from)) != std::string::npos;)
            s.replace(at, from.size(), to);
    return s;
}

// `withDatasheet`: the FMU carries documentation/datasheet.pdf, linked from the page.
std::string documentationHtml(const core::Design& d, const FmuModel& m,
                              const std::vector<FmuVariable>& vars, bool withDatasheet) {
    using namespace tinyxml2;
    XMLDocument doc;
    doc.InsertEndChild(doc.NewUnknown("DOCTYPE html"));
    XMLElement* html = doc.NewElement("html");
    doc.InsertEndChild(html);
    XMLElement* head = html->InsertNewChildElement("head");
    head->InsertNewChildElement("meta")->SetAttribute("charset", "utf-8");
    head->InsertNewChildElement("title")->SetText(d.name.c_str());
    XMLElement* body = html->InsertNewChildElement("body");
    body->InsertNewChildElement("h1")->SetText(("Bushing " + d.name).c_str());
    body->InsertNewChildElement("p")->SetText(
        ("FMI 2.0 " +
         std::string(m.modelExchange() ? "Model Exchange and Co-Simulation" : "Co-Simulation") +
         " FMU written by Bushing Designer " + std::string(BUSHING_VERSION) +
         ". Inputs and outputs in " + core::unitSystemName(m.units) +
         " (rotations in rad); parameters in the design's units, fixed after "
         "initialisation: the FMU calibrates itself from them when initialisation ends.")
            .c_str());
    if (withDatasheet) {
        XMLElement* sheet = body->InsertNewChildElement("p");
        sheet->InsertNewText("The design's datasheet: ");
        XMLElement* link = sheet->InsertNewChildElement("a");
        link->SetAttribute("href", "datasheet.pdf");
        link->SetText("datasheet.pdf");
    }
    for (const auto& [dir, dd] : m.directions) {
        body->InsertNewChildElement("h2")->SetText(
            ("Direction " + std::string(core::directionName(dir)) + ": " +
             std::string(core::bushingTypeName(dd.type)) +
             (dd.type == core::BushingType::Rubber
                  ? ", routine " + std::string(core::routineName(dd.routine))
                  : std::string()))
                .c_str());
        XMLElement* table = body->InsertNewChildElement("table");
        XMLElement* hr = table->InsertNewChildElement("tr");
        for (const char* h : {"parameter", "value", "unit", "what it is"})
            hr->InsertNewChildElement("th")->SetText(h);
        for (const FmuVariable& v : vars) {
            if (v.kind != VariableKind::Parameter || v.direction != core::directionIndex(dir))
                continue;
            XMLElement* tr = table->InsertNewChildElement("tr");
            tr->InsertNewChildElement("td")->SetText(v.name.c_str());
            tr->InsertNewChildElement("td")->SetText(num(v.start).c_str());
            tr->InsertNewChildElement("td")->SetText(v.unit.c_str());
            tr->InsertNewChildElement("td")->SetText(v.description.c_str());
        }
        // the derived model, as the datasheet and `bushing-cli calibrate` state it
        XMLElement* ul = body->InsertNewChildElement("ul");
        for (const std::string& line : core::derivedParameters(dir, dd).lines)
            ul->InsertNewChildElement("li")->SetText(plain(line).c_str());
    }
    return toString(doc);
}

}  // namespace

std::string modelDescriptionXml(const core::Design& d, const FmuOptions& o,
                                const std::string& modelIdentifier) {
    using namespace tinyxml2;
    const FmuModel m = modelOf(d, o.units);
    const std::vector<FmuVariable> vars = fmuVariables(m);
    XMLDocument doc;
    doc.InsertEndChild(doc.NewDeclaration());
    XMLElement* root = doc.NewElement("fmiModelDescription");
    doc.InsertEndChild(root);
    root->SetAttribute("fmiVersion", "2.0");
    root->SetAttribute("modelName", d.name.empty() ? modelIdentifier.c_str() : d.name.c_str());
    root->SetAttribute("guid", fmuGuid(modelResourceText(m)).c_str());
    root->SetAttribute("description",
                       "Rubber bushing (Bushing Designer): forces and torques of the modelled "
                       "directions from the relative displacement and velocity of two markers");
    root->SetAttribute("generationTool",
                       ("Bushing Designer " + std::string(BUSHING_VERSION)).c_str());
    root->SetAttribute("generationDateAndTime",
                       (o.timestamp.empty() ? nowIso8601() : o.timestamp).c_str());
    root->SetAttribute("variableNamingConvention", "flat");
    // Model Exchange: one event indicator per direction, its velocity (the friction element's
    // memory changes at its zeros, in event mode)
    const bool me = m.modelExchange();
    root->SetAttribute("numberOfEventIndicators",
                       me ? static_cast<unsigned>(m.directions.size()) : 0u);

    if (me) {
        XMLElement* mx = root->InsertNewChildElement("ModelExchange");
        mx->SetAttribute("modelIdentifier", modelIdentifier.c_str());
        mx->SetAttribute("needsExecutionTool", "false");
        mx->SetAttribute("completedIntegratorStepNotNeeded", "true");
        mx->SetAttribute("canBeInstantiatedOnlyOncePerProcess", "false");
        mx->SetAttribute("canNotUseMemoryManagementFunctions", "true");
        mx->SetAttribute("canGetAndSetFMUstate", "false");
        mx->SetAttribute("canSerializeFMUstate", "false");
        mx->SetAttribute("providesDirectionalDerivative", "false");
    }
    XMLElement* cs = root->InsertNewChildElement("CoSimulation");
    cs->SetAttribute("modelIdentifier", modelIdentifier.c_str());
    cs->SetAttribute("needsExecutionTool", "false");
    cs->SetAttribute("canHandleVariableCommunicationStepSize", "true");
    cs->SetAttribute("canInterpolateInputs", "false");
    cs->SetAttribute("maxOutputDerivativeOrder", 0);
    cs->SetAttribute("canRunAsynchronuously", "false");  // (the standard's spelling)
    cs->SetAttribute("canBeInstantiatedOnlyOncePerProcess", "false");
    cs->SetAttribute("canNotUseMemoryManagementFunctions", "true");
    cs->SetAttribute("canGetAndSetFMUstate", "false");
    cs->SetAttribute("canSerializeFMUstate", "false");
    cs->SetAttribute("providesDirectionalDerivative", "false");

    std::set<std::string> units;
    for (const FmuVariable& v : vars)
        if (!v.unit.empty()) units.insert(v.unit);
    XMLElement* ud = root->InsertNewChildElement("UnitDefinitions");
    for (const std::string& u : units) {
        XMLElement* e = ud->InsertNewChildElement("Unit");
        e->SetAttribute("name", u.c_str());
        const auto it = baseUnits().find(u);
        if (it == baseUnits().end()) continue;
        XMLElement* b = e->InsertNewChildElement("BaseUnit");
        const BaseUnit& bu = it->second;
        if (bu.kg) b->SetAttribute("kg", bu.kg);
        if (bu.m) b->SetAttribute("m", bu.m);
        if (bu.s) b->SetAttribute("s", bu.s);
        if (bu.rad) b->SetAttribute("rad", bu.rad);
        if (bu.factor != 1.0) b->SetAttribute("factor", num(bu.factor).c_str());
    }
    XMLElement* lc = root->InsertNewChildElement("LogCategories");
    lc->InsertNewChildElement("Category")->SetAttribute("name", "logStatusError");
    XMLElement* de = root->InsertNewChildElement("DefaultExperiment");
    de->SetAttribute("startTime", "0");
    de->SetAttribute("stopTime", "1");
    de->SetAttribute("stepSize", "0.001");

    XMLElement* mv = root->InsertNewChildElement("ModelVariables");
    std::map<unsigned, std::size_t> indexOf;  // value reference -> 1-based index
    for (std::size_t i = 0; i < vars.size(); ++i) {
        const FmuVariable& v = vars[i];
        indexOf[v.valueReference] = i + 1;
        XMLElement* sv = mv->InsertNewChildElement("ScalarVariable");
        sv->SetAttribute("name", v.name.c_str());
        sv->SetAttribute("valueReference", v.valueReference);
        sv->SetAttribute("description", v.description.c_str());
        XMLElement* t = nullptr;
        switch (v.kind) {
            case VariableKind::Displacement:
            case VariableKind::Velocity:
                sv->SetAttribute("causality", "input");
                sv->SetAttribute("variability", "continuous");
                t = sv->InsertNewChildElement("Real");
                t->SetAttribute("start", "0");
                break;
            case VariableKind::Force:
                sv->SetAttribute("causality", "output");
                sv->SetAttribute("variability", "continuous");
                sv->SetAttribute("initial", "calculated");
                t = sv->InsertNewChildElement("Real");
                break;
            case VariableKind::State:
            case VariableKind::Derivative:
                sv->SetAttribute("causality", "local");
                sv->SetAttribute("variability", "continuous");
                sv->SetAttribute("initial", "calculated");
                t = sv->InsertNewChildElement("Real");
                break;
            case VariableKind::Parameter:
                sv->SetAttribute("causality", "parameter");
                sv->SetAttribute("variability", "fixed");
                sv->SetAttribute("initial", "exact");
                t = sv->InsertNewChildElement(v.integer ? "Integer" : "Real");
                t->SetAttribute("start", num(v.start).c_str());
                break;
        }
        if (!v.integer && !v.unit.empty()) t->SetAttribute("unit", v.unit.c_str());
        if (v.kind == VariableKind::Derivative)
            t->SetAttribute(
                "derivative",
                static_cast<unsigned>(indexOf.at(kFirstStateVr + static_cast<unsigned>(v.state))));
    }

    // ModelStructure: outputs and derivatives depend on their direction's inputs and
    // states; at initialisation every calculated variable is an unknown.
    XMLElement* ms = root->InsertNewChildElement("ModelStructure");
    auto knownOf = [&](const FmuVariable& v) {
        const unsigned dir = static_cast<unsigned>(v.direction);
        std::vector<std::size_t> k = {indexOf.at(kDisplacementVr + dir),
                                      indexOf.at(kVelocityVr + dir)};
        for (const FmuVariable& s : vars)
            if (s.kind == VariableKind::State && s.direction == v.direction)
                k.push_back(indexOf.at(s.valueReference));
        std::sort(k.begin(), k.end());
        return k;
    };
    auto unknowns = [&](XMLElement* parent, VariableKind kind, bool dependencies) {
        for (const FmuVariable& v : vars) {
            if (v.kind != kind) continue;
            XMLElement* u = parent->InsertNewChildElement("Unknown");
            u->SetAttribute("index", static_cast<unsigned>(indexOf.at(v.valueReference)));
            if (dependencies) u->SetAttribute("dependencies", indexList(knownOf(v)).c_str());
        }
    };
    unknowns(ms->InsertNewChildElement("Outputs"), VariableKind::Force, true);
    if (me) unknowns(ms->InsertNewChildElement("Derivatives"), VariableKind::Derivative, true);
    // (in index order: forces, then states and derivatives interleaved as declared)
    XMLElement* init = ms->InsertNewChildElement("InitialUnknowns");
    for (std::size_t i = 0; i < vars.size(); ++i) {
        const VariableKind k = vars[i].kind;
        if (k == VariableKind::Force || k == VariableKind::State || k == VariableKind::Derivative)
            init->InsertNewChildElement("Unknown")->SetAttribute("index",
                                                                 static_cast<unsigned>(i + 1));
    }
    return toString(doc);
}

void writeFmu(const core::Design& d, const FmuOptions& o, const std::string& path) {
    const std::string id = o.modelIdentifier.empty() ? identifierOf(path) : o.modelIdentifier;
    const FmuModel m = modelOf(d, o.units);
    // the zip's entries; libzip reads the buffers when the archive is closed
    std::vector<std::pair<std::string, std::string>> texts = {
        {"modelDescription.xml", modelDescriptionXml(d, o, id)},
        {"resources/model.txt", modelResourceText(m)},
        {"resources/design.json", core::designToJson(d)},
        {"documentation/index.html",
         documentationHtml(d, m, fmuVariables(m), !o.datasheetPdf.empty())},
    };
    if (!o.datasheetPdf.empty()) texts.push_back({"documentation/datasheet.pdf", o.datasheetPdf});
    std::vector<std::pair<std::string, std::string>> files = {
        {"binaries/linux64/" + id + ".so", o.linux64Binary}};
    if (!o.win64Binary.empty()) files.push_back({"binaries/win64/" + id + ".dll", o.win64Binary});
    for (const auto& [entry, file] : files)
        if (!std::filesystem::is_regular_file(file))
            throw InputError(file, 0, 0, "", "the FMU binary for " + entry + " is not there");

    const std::string tmp = path + ".tmp";
    int err = 0;
    zip_t* z = zip_open(tmp.c_str(), ZIP_CREATE | ZIP_TRUNCATE, &err);
    if (!z)
        throw InputError(tmp, 0, 0, "",
                         "cannot create the FMU (libzip error " + std::to_string(err) + ")");
    auto check = [&](bool ok, const std::string& what) {
        if (ok) return;
        const std::string msg = what + ": " + zip_strerror(z);
        zip_discard(z);
        std::filesystem::remove(tmp);
        throw InputError(path, 0, 0, "", msg);
    };
    for (const auto& [entry, text] : texts) {
        zip_source_t* s = zip_source_buffer(z, text.data(), text.size(), 0);
        check(s != nullptr, entry);
        if (zip_file_add(z, entry.c_str(), s, ZIP_FL_ENC_UTF_8) < 0) {
            zip_source_free(s);
            check(false, entry);
        }
    }
    for (const auto& [entry, file] : files) {
        zip_source_t* s = zip_source_file(z, file.c_str(), 0, -1);
        check(s != nullptr, file);
        if (zip_file_add(z, entry.c_str(), s, ZIP_FL_ENC_UTF_8) < 0) {
            zip_source_free(s);
            check(false, entry);
        }
    }
    if (zip_close(z) != 0) {
        const std::string msg = zip_strerror(z);
        zip_discard(z);
        std::filesystem::remove(tmp);
        throw InputError(path, 0, 0, "", "cannot write the FMU: " + msg);
    }
    std::error_code ec;
    std::filesystem::rename(tmp, path, ec);
    if (ec) {
        std::filesystem::remove(tmp);
        throw InputError(path, 0, 0, "", "cannot write the FMU: " + ec.message());
    }
}

}  // namespace bushing::fmu
