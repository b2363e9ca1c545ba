#include "bushing/core/design.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <set>
#include <vector>

#include "bushing/core/atomic_file.hpp"
#include "bushing/core/validity.hpp"
#include "default_design_json.hpp"

namespace bushing::core {

using nlohmann::json;

namespace {

struct Reader {
    const std::string& src;

    [[noreturn]] void fail(const std::string& key, const std::string& msg) const {
        throw InputError(src, 0, 0, key, msg);
    }

    const json& object(const json& j, const std::string& key) const {
        if (!j.is_object()) fail(key, std::string("must be an object, found ") + j.type_name());
        return j;
    }

    void allowOnly(const json& j, const std::string& path,
                   std::initializer_list<const char*> keys) const {
        for (auto it = j.begin(); it != j.end(); ++it) {
            bool known = false;
            for (const char* k : keys) known = known || it.key() == k;
            if (!known) {
                std::string list;
                for (const char* k : keys) list += (list.empty() ? "" : ", ") + std::string(k);
                fail(path.empty() ? it.key() : path + "." + it.key(),
                     "unknown key (expected one of: " + list + ")");
            }
        }
    }

    // Reads j[name] into v if present. Range: "pos" > 0, "nonneg" >= 0, "phase" (0, 90).
    void number(const json& j, const std::string& path, const char* name, double& v,
                const char* range) const {
        const auto it = j.find(name);
        if (it == j.end()) return;
        const std::string key = path + "." + name;
        if (!it->is_number()) fail(key, std::string("must be a number, found ") + it->type_name());
        const double x = it->get<double>();
        if (!std::isfinite(x)) fail(key, "must be a finite number");
        const std::string r = range;
        if (r == "pos" && !(x > 0.0)) fail(key, "must be positive, found " + it->dump());
        if (r == "nonneg" && x < 0.0) fail(key, "must not be negative, found " + it->dump());
        if (r == "phase" && !(x > 0.0 && x < 90.0))
            fail(key, "must lie between 0 and 90 degrees, found " + it->dump());
        v = x;
    }
};

// Detects duplicate keys, which nlohmann would silently resolve to the last one.
struct DuplicateKeyCheck {
    std::vector<std::set<std::string>> seen;
    std::vector<std::string> path;
    std::string pendingKey;
    std::string duplicate;
    bool operator()(int /*depth*/, json::parse_event_t ev, json& parsed) {
        switch (ev) {
            case json::parse_event_t::object_start:
                seen.emplace_back();
                path.push_back(pendingKey);
                break;
            case json::parse_event_t::object_end:
                if (!seen.empty()) seen.pop_back();
                if (!path.empty()) path.pop_back();
                break;
            case json::parse_event_t::key: {
                pendingKey = parsed.get<std::string>();
                if (!seen.empty() && !seen.back().insert(pendingKey).second && duplicate.empty()) {
                    std::string p;
                    for (std::size_t i = 1; i < path.size(); ++i) p += path[i] + ".";
                    duplicate = p + pendingKey;
                }
                break;
            }
            case json::parse_event_t::array_start:
                path.push_back(pendingKey);
                break;
            case json::parse_event_t::array_end:
                if (!path.empty()) path.pop_back();
                break;
            default:
                break;
        }
        return true;
    }
};

void lineColumn(const std::string& text, std::size_t byte, int& line, int& col) {
    line = 1;
    col = 1;
    for (std::size_t i = 0; i < byte && i < text.size(); ++i) {
        if (text[i] == '\n') {
            ++line;
            col = 1;
        } else {
            ++col;
        }
    }
}

DirectionDesign readDirection(const Reader& r, const json& j, const std::string& path) {
    r.object(j, path);
    r.allowOnly(
        j, path,
        {"type", "routine", "calibration", "elastic", "viscous", "linear", "hydro", "comment"});
    DirectionDesign d;
    if (auto it = j.find("type"); it != j.end()) {
        if (!it->is_string()) r.fail(path + ".type", "must be a string");
        const std::string t = it->get<std::string>();
        if (t == "rubber")
            d.type = BushingType::Rubber;
        else if (t == "linear")
            d.type = BushingType::Linear;
        else if (t == "hydro")
            d.type = BushingType::Hydro;
        else
            r.fail(path + ".type",
                   "unknown bushing type '" + t + "' (expected rubber, linear or hydro)");
    }
    if (auto it = j.find("linear"); it != j.end()) {
        const std::string p = path + ".linear";
        r.object(*it, p);
        r.allowOnly(*it, p, {"k", "c", "loss_angle_deg", "frequency_hz"});
        LinearInputs& l = d.linear;
        r.number(*it, p, "k", l.kNPerMm, "pos");
        const bool hasC = it->contains("c"), hasLoss = it->contains("loss_angle_deg");
        if (hasC && hasLoss)
            r.fail(p, "give either c or loss_angle_deg (with frequency_hz), not both");
        if (it->contains("frequency_hz") && !hasLoss)
            r.fail(p + ".frequency_hz", "only meaningful with loss_angle_deg");
        r.number(*it, p, "c", l.cNsPerMm, "nonneg");
        if (hasLoss) {
            l.byLossAngle = true;
            r.number(*it, p, "loss_angle_deg", l.lossAngleDeg, "nonneg");
            if (!(l.lossAngleDeg < 90.0)) r.fail(p + ".loss_angle_deg", "must be below 90 degrees");
            r.number(*it, p, "frequency_hz", l.frequencyHz, "pos");
        }
        if (d.type != BushingType::Linear) r.fail(p, "a 'linear' block needs \"type\": \"linear\"");
    } else if (d.type == BushingType::Linear) {
        r.fail(path + ".linear",
               "missing: a linear direction needs {\"k\", \"c\"} or {\"k\", \"loss_angle_deg\", "
               "\"frequency_hz\"}");
    }
    if (auto it = j.find("hydro"); it != j.end()) {
        const std::string p = path + ".hydro";
        r.object(*it, p);
        r.allowOnly(*it, p, {"k_static", "peak_frequency_hz", "peak_loss_angle_deg", "k_high"});
        HydroInputs& h = d.hydro;
        r.number(*it, p, "k_static", h.kStaticNPerMm, "pos");
        r.number(*it, p, "peak_frequency_hz", h.peakFrequencyHz, "pos");
        r.number(*it, p, "peak_loss_angle_deg", h.peakLossAngleDeg, "phase");
        r.number(*it, p, "k_high", h.kHighNPerMm, "pos");
        if (d.type != BushingType::Hydro) r.fail(p, "a 'hydro' block needs \"type\": \"hydro\"");
    } else if (d.type == BushingType::Hydro) {
        r.fail(path + ".hydro",
               "missing: a hydro direction needs {\"k_static\", \"peak_frequency_hz\", "
               "\"peak_loss_angle_deg\", \"k_high\"}");
    }
    if (auto it = j.find("routine"); it != j.end()) {
        if (!it->is_string()) r.fail(path + ".routine", "must be a string");
        const auto routine = routineFromName(it->get<std::string>());
        if (!routine)
            r.fail(path + ".routine", "unknown routine '" + it->get<std::string>() +
                                          "' (expected exact, qs-phase, kmax or original)");
        d.routine = *routine;
    }
    if (auto it = j.find("calibration"); it != j.end()) {
        const std::string p = path + ".calibration";
        r.object(*it, p);
        r.allowOnly(*it, p,
                    {"frequency_hz", "qs_frequency_hz", "amplitude", "k_qs", "phase_qs_deg",
                     "k_dyn", "phase_dyn_deg", "ffmax", "kmax_friction"});
        CalibrationInputs& c = d.calibration;
        r.number(*it, p, "frequency_hz", c.frequencyHz, "pos");
        r.number(*it, p, "qs_frequency_hz", c.qsFrequencyHz, "pos");
        r.number(*it, p, "amplitude", c.amplitudeMm, "pos");
        r.number(*it, p, "k_qs", c.kQsNPerMm, "pos");
        r.number(*it, p, "phase_qs_deg", c.phaseQsDeg, "phase");
        r.number(*it, p, "k_dyn", c.kDynNPerMm, "pos");
        r.number(*it, p, "phase_dyn_deg", c.phaseDynDeg, "phase");
        r.number(*it, p, "ffmax", c.ffmaxN, "pos");
        r.number(*it, p, "kmax_friction", c.kmaxFrictionNPerMm, "pos");
    }
    if (auto it = j.find("elastic"); it != j.end()) {
        const std::string p = path + ".elastic";
        r.object(*it, p);
        r.allowOnly(*it, p, {"k", "x1", "x2", "c1", "c2", "kmax"});
        ElasticParameters& e = d.elastic;
        r.number(*it, p, "k", e.kNPerMm, "pos");
        r.number(*it, p, "x1", e.x1Mm, "nonneg");
        r.number(*it, p, "x2", e.x2Mm, "pos");
        r.number(*it, p, "c1", e.c1NPerMm3, "nonneg");
        r.number(*it, p, "c2", e.c2NPerMm3, "nonneg");
        r.number(*it, p, "kmax", e.kmaxNPerMm, "pos");
    }
    if (auto it = j.find("viscous"); it != j.end()) {
        const std::string p = path + ".viscous";
        r.object(*it, p);
        r.allowOnly(*it, p, {"branches"});
        if (auto b = it->find("branches"); b != it->end()) {
            if (!b->is_number_integer()) r.fail(p + ".branches", "must be an integer");
            const auto n = b->get<long long>();
            if (n < 2 || n > 40)
                r.fail(p + ".branches", "must lie between 2 and 40, found " + b->dump());
            d.viscousBranches = static_cast<int>(n);
        }
    }
    return d;
}

}  // namespace

Design parseDesign(const std::string& text, const std::string& src) {
    if (text.find_first_not_of(" \t\r\n") == std::string::npos)
        throw InputError(src, 0, 0, "", "empty file: expected a bushing-design JSON object");
    DuplicateKeyCheck dup;
    json j;
    try {
        j = json::parse(text, std::ref(dup));
    } catch (const json::out_of_range& e) {
        // "number overflow parsing '1e999'": locate the literal for line and column
        const std::string what = e.what();
        int line = 0, col = 0;
        const auto q1 = what.find('\''), q2 = what.rfind('\'');
        if (q1 != std::string::npos && q2 > q1) {
            const auto at = text.find(what.substr(q1 + 1, q2 - q1 - 1));
            if (at != std::string::npos) lineColumn(text, at, line, col);
        }
        throw InputError(src, line, col, "",
                         "invalid JSON: number out of range (" +
                             (q1 != std::string::npos ? what.substr(q1) : what) + ")");
    } catch (const json::parse_error& e) {
        int line = 0, col = 0;
        lineColumn(text, e.byte > 0 ? e.byte - 1 : 0, line, col);
        std::string msg = e.what();
        // strip nlohmann's "[json.exception.parse_error.101] parse error at line 1, column 2: "
        if (auto p = msg.find(": ");
            p != std::string::npos && msg.rfind("[json.exception", 0) == 0) {
            const auto q = msg.find(": ", p + 2);
            msg = q != std::string::npos ? msg.substr(q + 2) : msg.substr(p + 2);
        }
        throw InputError(src, line, col, "", "invalid JSON: " + msg);
    }
    const Reader r{src};
    if (!dup.duplicate.empty()) r.fail(dup.duplicate, "duplicate key (each key may appear once)");
    if (!j.is_object())
        r.fail("", std::string("the design must be a JSON object, found ") + j.type_name());
    r.allowOnly(j, "", {"format", "version", "name", "directions", "measured", "comment"});
    const auto fmt = j.find("format");
    if (fmt == j.end()) r.fail("format", "missing (expected \"bushing-design\")");
    if (!fmt->is_string() || fmt->get<std::string>() != "bushing-design")
        r.fail("format", "must be \"bushing-design\", found " + fmt->dump());
    const auto ver = j.find("version");
    if (ver == j.end()) r.fail("version", "missing (expected 1)");
    if (!ver->is_number_integer()) r.fail("version", "must be the integer 1, found " + ver->dump());
    if (ver->get<long long>() != 1)
        r.fail("version",
               "version " + ver->dump() + " is not readable by this tool (it reads version 1)");
    Design d;
    if (auto it = j.find("name"); it != j.end()) {
        if (!it->is_string()) r.fail("name", "must be a string");
        d.name = it->get<std::string>();
    }
    if (auto it = j.find("measured"); it != j.end()) {
        if (!it->is_array()) r.fail("measured", "must be a list of {\"path\": ...} entries");
        for (std::size_t i = 0; i < it->size(); ++i) {
            const std::string p = "measured[" + std::to_string(i) + "]";
            const json& e = (*it)[i];
            r.object(e, p);
            r.allowOnly(e, p, {"path", "visible", "mapping", "units", "direction"});
            Design::MeasuredReference m;
            if (!e.contains("path") || !e["path"].is_string() ||
                e["path"].get<std::string>().empty())
                r.fail(p + ".path", "must be a non-empty file path");
            m.path = e["path"].get<std::string>();
            if (e.contains("visible")) {
                if (!e["visible"].is_boolean()) r.fail(p + ".visible", "must be true or false");
                m.visible = e["visible"].get<bool>();
            }
            if (e.contains("units")) {
                const json& un = e["units"];
                r.object(un, p + ".units");
                r.allowOnly(un, p + ".units",
                            {"time", "displacement", "force", "frequency", "amplitude", "stiffness",
                             "loss_angle"});
                std::pair<const char*, std::string*> fields[] = {
                    {"time", &m.units.time},           {"displacement", &m.units.displacement},
                    {"force", &m.units.force},         {"frequency", &m.units.frequency},
                    {"amplitude", &m.units.amplitude}, {"stiffness", &m.units.stiffness},
                    {"loss_angle", &m.units.lossAngle}};
                for (auto& [k, dst] : fields) {
                    if (!un.contains(k)) continue;
                    if (!un[k].is_string())
                        r.fail(p + ".units." + k, "must be a unit such as \"kN\"");
                    *dst = un[k].get<std::string>();
                }
            }
            if (e.contains("direction")) {
                const json& dn = e["direction"];
                const bool known =
                    dn.is_string() && std::find_if(std::begin(kDirectionNames),
                                                   std::end(kDirectionNames), [&](const char* n) {
                                                       return dn.get<std::string>() == n;
                                                   }) != std::end(kDirectionNames);
                if (!known)
                    r.fail(p + ".direction",
                           "must be one of \"x\", \"y\", \"z\", \"rx\", \"ry\", \"rz\"");
                m.direction = dn.get<std::string>();
            }
            if (e.contains("mapping")) {
                const json& mp = e["mapping"];
                r.object(mp, p + ".mapping");
                r.allowOnly(mp, p + ".mapping",
                            {"time", "displacement", "force", "frequency", "amplitude", "stiffness",
                             "loss_angle", "test"});
                std::pair<const char*, std::string*> fields[] = {
                    {"time", &m.mapping.time},
                    {"displacement", &m.mapping.displacement},
                    {"force", &m.mapping.force},
                    {"frequency", &m.mapping.frequency},
                    {"amplitude", &m.mapping.amplitude},
                    {"stiffness", &m.mapping.stiffness},
                    {"loss_angle", &m.mapping.lossAngle},
                    {"test", &m.mapping.test}};
                for (auto& [k, dst] : fields) {
                    if (!mp.contains(k)) continue;
                    if (!mp[k].is_string()) r.fail(p + ".mapping." + k, "must be a column name");
                    *dst = mp[k].get<std::string>();
                }
            }
            d.measured.push_back(m);
        }
    }
    const auto dirs = j.find("directions");
    if (dirs == j.end())
        r.fail("directions", "missing: a design needs at least one direction (\"x\")");
    r.object(*dirs, "directions");
    r.allowOnly(*dirs, "directions", {"x", "y", "z", "rx", "ry", "rz"});
    if (dirs->empty()) r.fail("directions", "empty: a design needs at least one direction (\"x\")");
    for (auto it = dirs->begin(); it != dirs->end(); ++it) {
        const std::string path = "directions." + it.key();
        if (it.value().is_object() && it.value().contains("same_as")) {
            r.allowOnly(it.value(), path, {"same_as", "comment"});
            const json& t = it.value()["same_as"];
            if (!t.is_string()) r.fail(path + ".same_as", "must be a direction name such as \"x\"");
            d.sameAs[it.key()] = t.get<std::string>();
            if (auto c = it.value().find("comment"); c != it.value().end())
                d.commentsJson[it.key()] = c->dump();
            continue;
        }
        d.directions[it.key()] = readDirection(r, it.value(), path);
        if (auto c = it.value().find("comment"); c != it.value().end())
            d.commentsJson[it.key()] = c->dump();
    }
    if (auto c = j.find("comment"); c != j.end()) d.commentsJson[""] = c->dump();
    for (const auto& [dir, target] : d.sameAs) {
        const std::string key = "directions." + dir + ".same_as";
        if (target == dir) r.fail(key, "a direction cannot be the same as itself");
        if (!d.directions.count(target))
            r.fail(key, "'" + target +
                            "' is not a direction defined in this file (same_as must name a "
                            "direction with its own inputs)");
        if (isRotational(dir) != isRotational(target))
            r.fail(key, "'" + dir + "' and '" + target +
                            "' differ in kind (translational vs rotational): their units differ");
    }
    return d;
}

Design loadDesign(const std::string& path) {
    return parseDesign(readTextFile(path, 16u << 20), path);
}

std::string designToJson(const Design& d) {
    using ojson = nlohmann::ordered_json;
    ojson dirs = ojson::object();
    for (const char* name : kDirectionNames) {
        if (const auto s = d.sameAs.find(name); s != d.sameAs.end()) {
            dirs[name] = {{"same_as", s->second}};
            continue;
        }
        const auto it = d.directions.find(name);
        if (it == d.directions.end()) continue;
        const DirectionDesign& r = it->second;
        if (r.type == BushingType::Linear) {
            ojson lin = {{"k", r.linear.kNPerMm}};
            if (r.linear.byLossAngle) {
                lin["loss_angle_deg"] = r.linear.lossAngleDeg;
                lin["frequency_hz"] = r.linear.frequencyHz;
            } else {
                lin["c"] = r.linear.cNsPerMm;
            }
            dirs[name] = {{"type", "linear"}, {"linear", lin}};
            continue;
        }
        if (r.type == BushingType::Hydro) {
            dirs[name] = {{"type", "hydro"},
                          {"hydro",
                           {{"k_static", r.hydro.kStaticNPerMm},
                            {"peak_frequency_hz", r.hydro.peakFrequencyHz},
                            {"peak_loss_angle_deg", r.hydro.peakLossAngleDeg},
                            {"k_high", r.hydro.kHighNPerMm}}}};
            continue;
        }
        const CalibrationInputs& c = r.calibration;
        const ElasticParameters& e = r.elastic;
        ojson cal = {{"frequency_hz", c.frequencyHz},        {"qs_frequency_hz", c.qsFrequencyHz},
                     {"amplitude", c.amplitudeMm},           {"k_qs", c.kQsNPerMm},
                     {"phase_qs_deg", c.phaseQsDeg},         {"k_dyn", c.kDynNPerMm},
                     {"phase_dyn_deg", c.phaseDynDeg},       {"ffmax", c.ffmaxN},
                     {"kmax_friction", c.kmaxFrictionNPerMm}};
        ojson el = {{"k", e.kNPerMm},    {"x1", e.x1Mm},      {"x2", e.x2Mm},
                    {"c1", e.c1NPerMm3}, {"c2", e.c2NPerMm3}, {"kmax", e.kmaxNPerMm}};
        dirs[name] = {{"type", "rubber"},
                      {"routine", std::string(routineName(r.routine))},
                      {"calibration", cal},
                      {"elastic", el},
                      {"viscous", {{"branches", r.viscousBranches}}}};
    }
    // comments back where they were, as written
    for (const auto& [where, text] : d.commentsJson) {
        if (where.empty() || !dirs.contains(where)) continue;
        dirs[where]["comment"] = ojson::parse(text);
    }
    ojson j = {{"format", "bushing-design"}, {"version", 1}, {"name", d.name}};
    if (const auto c = d.commentsJson.find(""); c != d.commentsJson.end())
        j["comment"] = ojson::parse(c->second);
    j["directions"] = dirs;
    if (!d.measured.empty()) {
        ojson list = ojson::array();
        for (const auto& m : d.measured) {
            ojson e = {{"path", m.path}, {"visible", m.visible}};
            if (m.direction != "x") e["direction"] = m.direction;
            ojson mp = ojson::object();
            const std::pair<const char*, const std::string*> fields[] = {
                {"time", &m.mapping.time},
                {"displacement", &m.mapping.displacement},
                {"force", &m.mapping.force},
                {"frequency", &m.mapping.frequency},
                {"amplitude", &m.mapping.amplitude},
                {"stiffness", &m.mapping.stiffness},
                {"loss_angle", &m.mapping.lossAngle},
                {"test", &m.mapping.test}};
            for (const auto& [k, v] : fields)
                if (!v->empty()) mp[k] = *v;
            if (!mp.empty()) e["mapping"] = mp;
            ojson un = ojson::object();
            const std::pair<const char*, const std::string*> units[] = {
                {"time", &m.units.time},           {"displacement", &m.units.displacement},
                {"force", &m.units.force},         {"frequency", &m.units.frequency},
                {"amplitude", &m.units.amplitude}, {"stiffness", &m.units.stiffness},
                {"loss_angle", &m.units.lossAngle}};
            for (const auto& [k, v] : units)
                if (!v->empty()) un[k] = *v;
            if (!un.empty()) e["units"] = un;
            list.push_back(e);
        }
        j["measured"] = list;
    }
    return j.dump(2) + "\n";
}

std::string resolveMeasuredPath(const std::string& designPath, const std::string& referencePath) {
    namespace fs = std::filesystem;
    const fs::path ref(referencePath);
    if (ref.is_absolute() || designPath.empty()) return referencePath;
    return (fs::path(designPath).parent_path() / ref).lexically_normal().string();
}

std::string measuredReferencePath(const std::string& designPath, const std::string& filePath) {
    namespace fs = std::filesystem;
    const fs::path file = fs::absolute(fs::path(filePath)).lexically_normal();
    if (designPath.empty()) return file.string();
    const fs::path folder = fs::absolute(fs::path(designPath)).parent_path().lexically_normal();
    if (file.root_name() != folder.root_name()) return file.string();
    const fs::path rel = file.lexically_relative(folder);
    if (rel.empty()) return file.string();
    // only the root in common ("/srv/x.csv" from "/home/a"): the absolute path reads better
    std::size_t up = 0, depth = 0;
    for (const fs::path& part : rel) up += part == "..";
    for (const fs::path& part : folder.relative_path()) depth += !part.empty();
    return up >= depth ? file.string() : rel.string();
}

Design rebaseMeasuredReferences(Design d, const std::string& fromDesignPath,
                                const std::string& toDesignPath) {
    for (Design::MeasuredReference& m : d.measured)
        m.path = measuredReferencePath(toDesignPath, resolveMeasuredPath(fromDesignPath, m.path));
    return d;
}

bool isRotational(const std::string& direction) {
    return direction.size() == 2 && direction[0] == 'r';
}

std::vector<std::pair<std::string, DirectionDesign>> modelledDirections(const Design& d) {
    std::vector<std::pair<std::string, DirectionDesign>> out;
    for (const char* name : kDirectionNames) {
        if (const auto s = d.sameAs.find(name); s != d.sameAs.end()) {
            if (const auto t = d.directions.find(s->second); t != d.directions.end())
                out.emplace_back(name, t->second);
            continue;
        }
        if (const auto it = d.directions.find(name); it != d.directions.end())
            out.emplace_back(name, it->second);
    }
    return out;
}

std::vector<Issue> validateDesign(const Design& d) {
    std::vector<Issue> out;
    for (const char* name : kDirectionNames) {
        const auto it = d.directions.find(name);
        if (it == d.directions.end()) {
            if (!d.sameAs.count(name))
                out.push_back({Severity::Warning,
                               {std::string("directions.") + name},
                               std::string("direction ") + name +
                                   " is not modelled: it is exported as zero stiffness"});
            continue;
        }
        for (Issue i : validate(it->second)) {
            for (auto& k : i.inputs) k = std::string("directions.") + name + "." + k;
            out.push_back(std::move(i));
        }
    }
    return out;
}

void saveDesign(const Design& d, const std::string& path) {
    writeFileAtomically(path, designToJson(d));
}

std::string defaultDesignJson() {
    return detail::kDefaultDesignJson;
}

Design defaultDesign() {
    return parseDesign(defaultDesignJson(), "built-in default design");
}

}  // namespace bushing::core
