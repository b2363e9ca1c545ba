#include "bushing/core/design/design.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <set>
#include <vector>

#include "bushing/core/design/inputs.hpp"
#include "bushing/core/support/atomic_file.hpp"
#include "default_design_json.hpp"
#include "support/csv_tokenizer.hpp"

namespace bushing::core {

using nlohmann::json;

namespace {

struct Reader {
    const std::string& src;
    int version = kDesignFormatVersion;

    [[noreturn]] void fail(const std::string& key, const std::string& msg) const {
        throw InputError(src, 0, 0, key, msg);
    }

    const json& object(const json& j, const std::string& key) const {
        if (!j.is_object()) fail(key, std::string("must be an object, found ") + j.type_name());
        return j;
    }

    void allowOnly(const json& j, const std::string& path,
                   const std::vector<std::string>& keys) const {
        for (auto it = j.begin(); it != j.end(); ++it) {
            if (std::find(keys.begin(), keys.end(), it.key()) != keys.end()) continue;
            std::string list;
            for (const std::string& k : keys) list += (list.empty() ? "" : ", ") + k;
            fail(path.empty() ? it.key() : path + "." + it.key(),
                 "unknown key (expected one of: " + list + ")");
        }
    }

    // Reads the input `in` from the block `j` (at `path`) into `d` if present, checked
    // against the input's range.
    void input(const json& j, const std::string& path, const InputDef& in,
               DirectionDesign& d) const {
        const auto it = j.find(std::string(in.fileName()));
        if (it == j.end()) return;
        const std::string key = path + "." + std::string(in.fileName());
        if (in.range.integer && !it->is_number_integer()) fail(key, "must be an integer");
        if (!it->is_number()) fail(key, std::string("must be a number, found ") + it->type_name());
        const double x = it->get<double>();
        if (!std::isfinite(x)) fail(key, "must be a finite number");
        if (!in.range.contains(x))
            fail(key,
                 "must " + in.range.describe(unitLabel(in.unit, false)) + ", found " + it->dump());
        in.set(d, x);
    }
};

// The blocks of a direction and the type that reads each.
struct Block {
    const char* name;
    BushingType type;
};
constexpr Block kBlocks[] = {{"calibration", BushingType::Rubber},
                             {"elastic", BushingType::Rubber},
                             {"viscous", BushingType::Rubber},
                             {"linear", BushingType::Linear},
                             {"hydro", BushingType::Hydro}};

// The file names of a block's inputs, in table order.
std::vector<std::string> blockKeys(std::string_view block) {
    std::vector<std::string> keys;
    for (const InputDef& in : designInputs())
        if (in.block() == block) keys.emplace_back(in.fileName());
    return keys;
}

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

// "kind" and "table" of an elastic block (version 2). The table's structure is checked
// here (rows of two finite numbers); what its values must satisfy (at least 3 points,
// deflection and force increasing) is the validity module's, which names the row.
void readElasticCurve(const Reader& r, const json& j, const std::string& path,
                      ElasticParameters& e) {
    if (const auto k = j.find("kind"); k != j.end()) {
        const std::optional<ElasticKind> kind =
            k->is_string() ? elasticKindFromName(k->get<std::string>()) : std::nullopt;
        if (!kind)
            r.fail(path + ".kind",
                   "must be one of \"polynomial\", \"polynomial-asymmetric\", \"table\", "
                   "found " +
                       k->dump());
        e.kind = *kind;
    }
    if (const auto t = j.find("table"); t != j.end()) {
        if (!t->is_array())
            r.fail(path + ".table", "must be a list of [deflection, force] points, found " +
                                        std::string(t->type_name()));
        e.table.clear();
        for (std::size_t i = 0; i < t->size(); ++i) {
            const json& row = (*t)[i];
            const std::string rp = path + ".table[" + std::to_string(i) + "]";
            if (!row.is_array() || row.size() != 2 || !row[0].is_number() || !row[1].is_number())
                r.fail(rp, "must be a [deflection, force] pair of numbers, found " + row.dump());
            const double x = row[0].get<double>(), f = row[1].get<double>();
            if (!std::isfinite(x) || !std::isfinite(f)) r.fail(rp, "must hold finite numbers");
            e.table.push_back({x, f});
        }
    } else if (e.kind == ElasticKind::Table) {
        r.fail(path + ".table", "missing: a \"table\" curve needs its [deflection, force] points");
    }
}

// Whether an elastic block is what version 1 holds: the symmetric polynomial and no table.
bool versionOneElastic(const ElasticParameters& e) {
    return e.kind == ElasticKind::Polynomial && e.table.empty();
}

DirectionDesign readDirection(const Reader& r, const json& j, const std::string& path) {
    r.object(j, path);
    std::vector<std::string> keys{"type", "routine", "comment", "origins"};
    for (const Block& b : kBlocks) keys.emplace_back(b.name);
    r.allowOnly(j, path, keys);
    DirectionDesign d;
    if (auto it = j.find("type"); it != j.end()) {
        if (!it->is_string()) r.fail(path + ".type", "must be a string");
        const std::string t = it->get<std::string>();
        const auto type = bushingTypeFromName(t);
        if (!type)
            r.fail(path + ".type",
                   "unknown bushing type '" + t + "' (expected rubber, linear or hydro)");
        d.type = *type;
    }
    if (auto it = j.find("routine"); it != j.end()) {
        if (!it->is_string()) r.fail(path + ".routine", "must be a string");
        const auto routine = routineFromName(it->get<std::string>());
        if (!routine) {
            std::string list;
            for (Routine k : allRoutines())
                list += (list.empty() ? "" : ", ") + std::string(routineName(k));
            r.fail(path + ".routine",
                   "unknown routine '" + it->get<std::string>() + "' (expected " + list + ")");
        }
        d.routine = *routine;
    }
    for (const Block& b : kBlocks) {
        const std::string p = path + "." + b.name;
        const auto it = j.find(b.name);
        const std::string typeName(bushingTypeName(b.type));
        if (it == j.end()) {
            if (b.type != BushingType::Rubber && d.type == b.type) {
                std::string list;
                for (const std::string& k : blockKeys(b.name))
                    list += (list.empty() ? "\"" : ", \"") + k + "\"";
                r.fail(p, "missing: a " + typeName + " direction needs {" + list + "}" +
                              (b.type == BushingType::Linear
                                   ? " with either c or loss_angle_deg and frequency_hz"
                                   : ""));
            }
            continue;
        }
        r.object(*it, p);
        std::vector<std::string> allowed = blockKeys(b.name);
        if (std::string_view(b.name) == "elastic" && r.version >= 2)
            allowed.insert(allowed.begin(), {"kind", "table"});
        else if (std::string_view(b.name) == "elastic")
            for (const char* k : {"kind", "table"})
                if (it->contains(k))
                    r.fail(p + "." + k,
                           "needs \"version\": 2 (version 1 files hold the symmetric "
                           "polynomial curve only)");
        r.allowOnly(*it, p, allowed);
        if (std::string_view(b.name) == "elastic") readElasticCurve(r, *it, p, d.elastic);
        if (b.type != BushingType::Rubber && d.type != b.type)
            r.fail(p, "a '" + typeName + "' block needs \"type\": \"" + typeName + "\"");
        if (b.type == BushingType::Linear) {
            // the damping is given one way: c, or a loss angle at a frequency
            const bool hasC = it->contains("c"), hasLoss = it->contains("loss_angle_deg");
            if (hasC && hasLoss)
                r.fail(p, "give either c or loss_angle_deg (with frequency_hz), not both");
            if (it->contains("frequency_hz") && !hasLoss)
                r.fail(p + ".frequency_hz", "only meaningful with loss_angle_deg");
            d.linear.byLossAngle = hasLoss;
        }
        for (const InputDef& in : designInputs())
            if (in.block() == b.name) r.input(*it, p, in, d);
    }
    if (auto it = j.find("origins"); it != j.end()) {
        // {"<key path>": {"origin": "assumed", "note": "..."}}; an input not listed is entered
        const std::string p = path + ".origins";
        r.object(*it, p);
        for (auto o = it->begin(); o != it->end(); ++o) {
            const std::string k = p + "." + o.key();
            if (!findInput(o.key()))
                r.fail(k, "not a design input (expected a key path such as calibration.k_dyn)");
            r.object(o.value(), k);
            r.allowOnly(o.value(), k, {"origin", "note"});
            const auto origin = o.value().find("origin");
            const std::optional<InputOrigin> which =
                origin != o.value().end() && origin->is_string()
                    ? inputOriginFromName(origin->get<std::string>())
                    : std::nullopt;
            if (!which)
                r.fail(k + ".origin",
                       "must be one of \"entered\", \"read-off-data\", \"fitted\", \"assumed\"");
            std::string note;
            if (const auto n = o.value().find("note"); n != o.value().end()) {
                if (!n->is_string()) r.fail(k + ".note", "must be a string");
                note = n->get<std::string>();
            }
            d.setOrigin(o.key(), *which, std::move(note));
        }
    }
    return d;
}

}  // namespace

namespace {

// The deepest nesting of arrays and objects a design file may hold: a design needs 4 levels;
// the free-form "comment" may hold more, but a JSON value nested deeper would overflow the
// stack of every recursive use (destruction, dump) of the parsed value.
constexpr int kMaxJsonDepth = 100;

// Refuses text nesting brackets deeper than kMaxJsonDepth (outside strings), before it is
// parsed, with the line and column of the first bracket too deep.
void checkJsonNesting(const std::string& text, const std::string& src) {
    int depth = 0, line = 1, col = 0;
    bool inString = false, escaped = false;
    for (const char c : text) {
        ++col;
        if (c == '\n') {
            ++line;
            col = 0;
        }
        if (inString) {
            if (escaped)
                escaped = false;
            else if (c == '\\')
                escaped = true;
            else if (c == '"')
                inString = false;
        } else if (c == '"') {
            inString = true;
        } else if (c == '[' || c == '{') {
            if (++depth > kMaxJsonDepth)
                throw InputError(src, line, col, "",
                                 "invalid JSON: nested deeper than " +
                                     std::to_string(kMaxJsonDepth) +
                                     " levels of arrays and objects");
        } else if (c == ']' || c == '}') {
            --depth;
        }
    }
}

}  // namespace

Design parseDesign(const std::string& text, const std::string& src) {
    if (text.find_first_not_of(" \t\r\n") == std::string::npos)
        throw InputError(src, 0, 0, "", "empty file: expected a bushing-design JSON object");
    detail::checkTextEncoding(text, src);  // UTF-16/32 and NUL bytes, with the line
    checkJsonNesting(text, src);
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
    Reader r{src};
    if (!dup.duplicate.empty()) r.fail(dup.duplicate, "duplicate key (each key may appear once)");
    if (!j.is_object())
        r.fail("", std::string("the design must be a JSON object, found ") + j.type_name());
    r.allowOnly(j, "", {"format", "version", "name", "directions", "measured", "comment"});
    const auto fmt = j.find("format");
    if (fmt == j.end()) r.fail("format", "missing (expected \"bushing-design\")");
    if (!fmt->is_string() || fmt->get<std::string>() != "bushing-design")
        r.fail("format", "must be \"bushing-design\", found " + fmt->dump());
    const auto ver = j.find("version");
    if (ver == j.end()) r.fail("version", "missing (expected 1 or 2)");
    if (!ver->is_number_integer())
        r.fail("version", "must be the integer 1 or 2, found " + ver->dump());
    if (ver->get<long long>() != 1 && ver->get<long long>() != 2)
        r.fail("version", "version " + ver->dump() +
                              " is not readable by this tool (it reads versions 1 and 2)");
    r.version = static_cast<int>(ver->get<long long>());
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
            // column names and units by role (measured_columns.hpp)
            for (const char* block : {"mapping", "units"}) {
                if (!e.contains(block)) continue;
                const bool units = std::string_view(block) == "units";
                const std::string bp = p + "." + block;
                const json& jb = e[block];
                r.object(jb, bp);
                std::vector<std::string> keys;
                for (ColumnRole role : kColumnRoles)
                    if (!units || m.units[role]) keys.emplace_back(columnRoleKey(role));
                r.allowOnly(jb, bp, keys);
                for (ColumnRole role : kColumnRoles) {
                    const std::string key(columnRoleKey(role));
                    if ((units && !m.units[role]) || !jb.contains(key)) continue;
                    if (!jb[key].is_string())
                        r.fail(bp + "." + key,
                               units ? "must be a unit such as \"kN\"" : "must be a column name");
                    (units ? *m.units[role] : m.mapping[role]) = jb[key].get<std::string>();
                }
            }
            if (e.contains("direction")) {
                const json& dn = e["direction"];
                const auto dir =
                    dn.is_string() ? directionFromName(dn.get<std::string>()) : std::nullopt;
                if (!dir)
                    r.fail(p + ".direction",
                           "must be one of \"x\", \"y\", \"z\", \"rx\", \"ry\", \"rz\"");
                m.direction = *dir;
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
    // the keys are "x" .. "rz" (allowOnly above); same_as targets are read as names
    std::map<Direction, std::string> sameAsNames;
    for (auto it = dirs->begin(); it != dirs->end(); ++it) {
        const Direction dir = *directionFromName(it.key());
        const std::string path = "directions." + it.key();
        if (it.value().is_object() && it.value().contains("same_as")) {
            r.allowOnly(it.value(), path, {"same_as", "comment"});
            const json& t = it.value()["same_as"];
            if (!t.is_string()) r.fail(path + ".same_as", "must be a direction name such as \"x\"");
            sameAsNames[dir] = t.get<std::string>();
        } else {
            d.directions[dir] = readDirection(r, it.value(), path);
        }
        if (auto c = it.value().find("comment"); c != it.value().end())
            d.commentsJson[it.key()] = c->dump();
    }
    if (auto c = j.find("comment"); c != j.end()) d.commentsJson[""] = c->dump();
    for (const auto& [dir, targetName] : sameAsNames) {
        const std::string name = directionName(dir);
        const std::string key = "directions." + name + ".same_as";
        const std::optional<Direction> target = directionFromName(targetName);
        if (target == dir) r.fail(key, "a direction cannot be the same as itself");
        if (!target || !d.directions.count(*target))
            r.fail(key, "'" + targetName +
                            "' is not a direction defined in this file (same_as must name a "
                            "direction with its own inputs)");
        if (isRotational(dir) != isRotational(*target))
            r.fail(key, "'" + name + "' and '" + targetName +
                            "' differ in kind (translational vs rotational): their units differ");
        d.sameAs[dir] = *target;
    }
    return d;
}

int designFormatVersion(const Design& d) {
    for (const auto& [direction, r] : d.directions)
        if (r.type == BushingType::Rubber && !versionOneElastic(r.elastic)) return 2;
    return 1;
}

Design loadDesign(const std::string& path) {
    return parseDesign(readTextFile(path, 16u << 20), path);
}

std::string designToJson(const Design& d) {
    using ojson = nlohmann::ordered_json;
    ojson dirs = ojson::object();
    for (Direction direction : kAllDirections) {
        const char* name = directionName(direction);
        if (const auto s = d.sameAs.find(direction); s != d.sameAs.end()) {
            dirs[name] = {{"same_as", directionName(s->second)}};
            continue;
        }
        const auto it = d.directions.find(direction);
        if (it == d.directions.end()) continue;
        const DirectionDesign& r = it->second;
        ojson dir = {{"type", std::string(bushingTypeName(r.type))}};
        if (r.type == BushingType::Rubber) dir["routine"] = std::string(routineName(r.routine));
        for (const Block& b : kBlocks) {
            if (b.type != r.type) continue;
            ojson block = ojson::object();
            const bool elastic = std::string_view(b.name) == "elastic";
            const bool polynomial = versionOneElastic(r.elastic);
            if (elastic && !polynomial)
                block["kind"] = std::string(elasticKindName(r.elastic.kind));
            for (const InputDef& in : designInputs()) {
                if (in.block() != b.name) continue;
                // a polynomial curve writes what version 1 holds; the other kinds (and a
                // polynomial that keeps a table) every input: the direction keeps them all,
                // so switching the kind back loses nothing
                if (elastic && polynomial && !elasticKindReads(ElasticKind::Polynomial, in.key))
                    continue;
                // rubber keeps every calibration point (another routine may read it); a
                // linear direction writes the damping the way it was given
                if (r.type == BushingType::Linear && !inputUsed(r, in.key)) continue;
                const std::string k(in.fileName());
                if (in.range.integer)
                    block[k] = static_cast<long long>(in.get(r));
                else
                    block[k] = in.get(r);
            }
            if (elastic && !polynomial) {
                ojson rows = ojson::array();
                for (const ElasticPoint& pt : r.elastic.table)
                    rows.push_back(ojson::array({pt.deflectionMm, pt.forceN}));
                block["table"] = rows;
            }
            dir[b.name] = block;
        }
        if (!r.origins.empty()) {
            ojson origins = ojson::object();
            for (const auto& [key, p] : r.origins) {
                ojson e = {{"origin", std::string(inputOriginName(p.origin))}};
                if (!p.note.empty()) e["note"] = p.note;
                origins[key] = e;
            }
            dir["origins"] = origins;
        }
        dirs[name] = dir;
    }
    // comments back where they were, as written
    for (const auto& [where, text] : d.commentsJson) {
        if (where.empty() || !dirs.contains(where)) continue;
        dirs[where]["comment"] = ojson::parse(text);
    }
    ojson j = {{"format", "bushing-design"}, {"version", designFormatVersion(d)}, {"name", d.name}};
    if (const auto c = d.commentsJson.find(""); c != d.commentsJson.end())
        j["comment"] = ojson::parse(c->second);
    j["directions"] = dirs;
    if (!d.measured.empty()) {
        ojson list = ojson::array();
        for (const auto& m : d.measured) {
            ojson e = {{"path", m.path}, {"visible", m.visible}};
            if (m.direction != Direction::X) e["direction"] = directionName(m.direction);
            ojson mp = ojson::object(), un = ojson::object();
            for (ColumnRole role : kColumnRoles) {
                const std::string key(columnRoleKey(role));
                if (!m.mapping[role].empty()) mp[key] = m.mapping[role];
                if (const std::string* u = m.units[role]; u && !u->empty()) un[key] = *u;
            }
            if (!mp.empty()) e["mapping"] = mp;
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

std::vector<std::pair<Direction, DirectionDesign>> modelledDirections(const Design& d) {
    std::vector<std::pair<Direction, DirectionDesign>> out;
    for (Direction dir : kAllDirections) {
        if (const auto s = d.sameAs.find(dir); s != d.sameAs.end()) {
            if (const auto t = d.directions.find(s->second); t != d.directions.end())
                out.emplace_back(dir, t->second);
            continue;
        }
        if (const auto it = d.directions.find(dir); it != d.directions.end())
            out.emplace_back(dir, it->second);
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
