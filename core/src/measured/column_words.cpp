#include "column_words.hpp"

#include <cctype>

namespace bushing::core::detail {

namespace {

using R = ColumnRole;
constexpr MeasuredMotion kAny = MeasuredMotion::Unstated;
constexpr MeasuredMotion kRot = MeasuredMotion::Rotational;

// Flags of a row: A alias (the whole name, first column wins), W read among other words,
// H also the end of a compound word.
struct Flags {
    bool alias, inNames, head;
};
constexpr Flags kAlias{true, false, false};     // whole name only: "t", "x"
constexpr Flags kAliasWord{true, true, false};  // "force", "Axial Force"
constexpr Flags kAliasHead{true, true, true};   // "Kraft", "Standardkraft"
constexpr Flags kWord{false, true, false};      // "Stroke", "Crosshead [mm]"
constexpr Flags kOther{false, true, false};     // names another quantity

RoleWordRow row(std::string_view phrase, std::optional<ColumnRole> role, Flags f,
                MeasuredMotion m = kAny) {
    return {phrase, role, m, f.alias, f.inNames, f.head};
}

}  // namespace

// What testing-machine and rig software write in their headers: universal testing
// machines (Zwick testXpert "Standardweg", "Standardkraft", "Prüfzeit", "Traversenweg";
// Instron Bluehill "Time", "Extension", "Load"; MTS TestSuite "Running Time", "Axial
// Displacement", "Axial Force"), servo-hydraulic elastomer rigs ("Actuator Position",
// "Stroke", "LVDT", "Load Cell", "Position Command/Feedback"), torsion rigs ("Angle",
// "Rotation", "Twist", "Drehwinkel", "Torque", "Drehmoment") and spreadsheets ("Zeit",
// "Weg", "Kraft"). A name none of these words is in may still say its role by its unit.
const std::vector<RoleWordRow>& roleWords() {
    static const std::vector<RoleWordRow> rows = {
        // time
        row("time", R::Time, kAliasWord),
        row("t", R::Time, kAlias),
        row("zeit", R::Time, kAliasHead),  // Prüfzeit, Versuchszeit, Messzeit
        row("sec", R::Time, kWord),
        row("elapsed", R::Time, kWord),
        // displacement along the axis
        row("displacement", R::Displacement, kAliasWord),
        row("disp", R::Displacement, kAliasWord),
        row("x", R::Displacement, kAlias),
        row("deflection", R::Displacement, kAliasWord),
        row("travel", R::Displacement, kAliasWord),  // standard travel
        row("position", R::Displacement, kAliasWord),
        row("weg", R::Displacement, kAliasHead),  // Standardweg, Traversenweg, Kolbenweg
        row("verschiebung", R::Displacement, kAliasWord),
        row("pos", R::Displacement, kWord),
        row("stroke", R::Displacement, kWord),
        row("crosshead", R::Displacement, kWord),
        row("traverse", R::Displacement, kWord),
        row("extension", R::Displacement, kWord),
        row("extensometer", R::Displacement, kWord),
        row("elongation", R::Displacement, kWord),
        row("lvdt", R::Displacement, kWord),
        row("deformation", R::Displacement, kWord),
        row("verformung", R::Displacement, kWord),
        row("hub", R::Displacement, kWord),
        row("l\u00e4ngen\u00e4nderung", R::Displacement, kWord),
        // displacement about the axis (torsion)
        row("angle", R::Displacement, kAliasWord, kRot),
        row("rotation", R::Displacement, kAliasWord, kRot),
        row("twist", R::Displacement, kAliasWord, kRot),
        row("winkel", R::Displacement, kAliasHead, kRot),  // Drehwinkel, Torsionswinkel
        row("drehwinkel", R::Displacement, kAliasWord, kRot),
        row("verdrehwinkel", R::Displacement, kAliasWord, kRot),
        row("verdrehung", R::Displacement, kAliasWord, kRot),
        // force along the axis
        row("force", R::Force, kAliasWord),
        row("f", R::Force, kAlias),
        row("load", R::Force, kAliasWord),   // load cell
        row("kraft", R::Force, kAliasHead),  // Standardkraft, Prüfkraft, Axialkraft
        // torque about the axis
        row("torque", R::Force, kAliasWord, kRot),
        row("moment", R::Force, kAliasHead, kRot),  // Drehmoment, Torsionsmoment
        row("drehmoment", R::Force, kAliasWord, kRot),
        // stiffness tables
        row("frequency", R::Frequency, kAliasWord),
        row("freq", R::Frequency, kAliasWord),
        row("frequenz", R::Frequency, kAliasWord),
        row("amplitude", R::Amplitude, kAliasWord),
        row("amp", R::Amplitude, kAlias),
        row("x0", R::Amplitude, kAlias),
        row("stiffness", R::Stiffness, kAliasWord),
        row("k dyn", R::Stiffness, kAliasWord),
        row("kdyn", R::Stiffness, kAliasWord),
        row("dynamic stiffness", R::Stiffness, kAliasWord),
        row("k", R::Stiffness, kAlias),
        row("k*", R::Stiffness, kAlias),
        row("steifigkeit", R::Stiffness, kAliasHead),
        row("torsional stiffness", R::Stiffness, kAliasWord, kRot),
        row("rotational stiffness", R::Stiffness, kAliasWord, kRot),
        row("drehsteifigkeit", R::Stiffness, kAliasWord, kRot),
        row("loss angle", R::LossAngle, kAliasWord),
        row("lossangle", R::LossAngle, kAliasWord),
        row("phase", R::LossAngle, kAliasWord),
        row("phase angle", R::LossAngle, kAliasWord),
        row("delta", R::LossAngle, kAlias),
        row("loss", R::LossAngle, kAlias),
        row("verlustwinkel", R::LossAngle, kAliasWord),
        row("phasenwinkel", R::LossAngle, kWord),
        // the test a row belongs to
        row("test", R::Test, kAlias),
        row("test id", R::Test, kAlias),
        row("id", R::Test, kAlias),
        row("case", R::Test, kAlias),
        row("run", R::Test, kAlias),
        // other quantities a rig writes next to them ("Displacement Rate", "Tensile strain")
        row("rate", std::nullopt, kOther),
        row("speed", std::nullopt, kOther),
        row("velocity", std::nullopt, kOther),
        row("geschwindigkeit", std::nullopt, kOther),
        row("strain", std::nullopt, kOther),
        row("dehnung", std::nullopt, kOther),
        row("stress", std::nullopt, kOther),
        row("spannung", std::nullopt, kOther),
    };
    return rows;
}

std::vector<std::string> nameWords(std::string_view name) {
    std::vector<std::string> words;
    std::string word;
    const auto flush = [&] {
        if (!word.empty()) words.push_back(word);
        word.clear();
    };
    const auto upper = [](char c) { return std::isupper(static_cast<unsigned char>(c)) != 0; };
    const auto lowerCase = [](char c) { return std::islower(static_cast<unsigned char>(c)) != 0; };
    for (std::size_t i = 0; i < name.size(); ++i) {
        const char c = name[i];
        if (c == ' ' || c == '_' || c == '.' || c == '-' || c == '/' || c == ':' || c == '\t' ||
            c == '"' || c == '\'') {
            flush();
            continue;
        }
        // camelCase: "axialForce" -> axial, force; "LVDTPosition" -> LVDT, Position
        if (upper(c) && i > 0 &&
            (lowerCase(name[i - 1]) ||
             (upper(name[i - 1]) && i + 1 < name.size() && lowerCase(name[i + 1]))))
            flush();
        word += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    }
    flush();
    return words;
}

NameReading readName(std::string_view name) {
    const std::vector<std::string> words = nameWords(name);
    if (words.empty()) return {};
    // the vocabulary's phrases as words, in the rows' order
    static const std::vector<std::vector<std::string>> phrases = [] {
        std::vector<std::vector<std::string>> all;
        for (const RoleWordRow& r : roleWords()) all.push_back(nameWords(r.phrase));
        return all;
    }();
    const std::vector<RoleWordRow>& rows = roleWords();
    // the whole name
    for (std::size_t i = 0; i < rows.size(); ++i)
        if (rows[i].alias && phrases[i] == words)
            return {rows[i].role, NameEvidence::Alias, rows[i].motion};
    // the phrases among the words: longest, whole word over compound end, last
    const RoleWordRow* best = nullptr;
    std::size_t bestLength = 0, bestAt = 0;
    bool bestWhole = false;
    for (std::size_t i = 0; i < rows.size(); ++i) {
        const RoleWordRow& r = rows[i];
        if (!r.inNames) continue;
        const std::vector<std::string>& p = phrases[i];
        for (std::size_t at = 0; at + p.size() <= words.size(); ++at) {
            bool whole = true, match = true;
            for (std::size_t k = 0; k < p.size() && match; ++k) {
                const std::string& w = words[at + k];
                if (w == p[k]) continue;
                // the end of a compound ("standardweg"): a one-word head only
                const bool compound = r.head && p.size() == 1 && w.size() > p[k].size() &&
                                      w.compare(w.size() - p[k].size(), p[k].size(), p[k]) == 0;
                whole = false;
                match = compound;
            }
            if (!match) continue;
            const bool better = !best || p.size() > bestLength ||
                                (p.size() == bestLength &&
                                 (whole > bestWhole || (whole == bestWhole && at >= bestAt)));
            if (!better) continue;
            best = &r;
            bestLength = p.size();
            bestAt = at;
            bestWhole = whole;
        }
    }
    if (!best) return {};
    if (!best->role) return {std::nullopt, NameEvidence::Other, MeasuredMotion::Unstated};
    return {best->role, NameEvidence::Word, best->motion};
}

}  // namespace bushing::core::detail
