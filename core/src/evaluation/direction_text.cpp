#include "bushing/core/evaluation/direction_text.hpp"

#include <regex>
#include <utility>

namespace bushing::core {

std::string inDirectionUnits(const std::string& text, Direction direction) {
    if (!isRotational(direction)) return text;
    static const std::regex unit(
        R"(([0-9]) ?(N/mm\^3|N\*s/mm|N s/mm|N/mm|mm|N)(?![A-Za-z0-9/*^]))");
    std::string out;
    std::size_t last = 0;
    for (auto it = std::sregex_iterator(text.begin(), text.end(), unit);
         it != std::sregex_iterator(); ++it) {
        const std::smatch& m = *it;
        const std::string u = m[2].str();
        const UnitKind kind = u == "mm"       ? UnitKind::Length
                              : u == "N"      ? UnitKind::Force
                              : u == "N/mm"   ? UnitKind::Stiffness
                              : u == "N/mm^3" ? UnitKind::Cubic
                                              : UnitKind::Damping;
        out += text.substr(last, static_cast<std::size_t>(m.position(0)) - last);
        out += m[1].str() + " " + unitLabel(kind, true);
        last = static_cast<std::size_t>(m.position(0) + m.length(0));
    }
    return out + text.substr(last);
}

std::string formatIssueIn(const Issue& issue, Direction direction) {
    return inDirectionUnits(formatIssue(issue), direction);
}

Direction issueDirection(const Issue& issue) {
    if (issue.inputs.empty()) return Direction::X;
    const std::string& key = issue.inputs.front();
    const std::string prefix = "directions.";
    if (key.rfind(prefix, 0) != 0) return Direction::X;
    const auto dot = key.find('.', prefix.size());
    return directionFromName(key.substr(prefix.size(), dot - prefix.size())).value_or(Direction::X);
}

std::string deviationTableIn(const DeviationTable& t, Direction direction) {
    return formatDeviationTable(t, isRotational(direction));
}

}  // namespace bushing::core
