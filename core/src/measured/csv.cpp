#include "bushing/core/measured/csv.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>

#include "bushing/core/measured/measured.hpp"
#include "bushing/core/support/atomic_file.hpp"
#include "bushing/core/support/errors.hpp"
#include "support/csv_tokenizer.hpp"
#include "support/text.hpp"

namespace bushing::core {

namespace {
// "s, ms, min" for an error message.
std::string unitList(ColumnRole r) {
    std::string s;
    for (std::string_view u : columnRoleUnits(r)) s += (s.empty() ? "" : ", ") + std::string(u);
    return s;
}
}  // namespace

DisplacementHistory parseDisplacementCsv(const std::string& text, const std::string& src,
                                         const ColumnMapping& mapping, int headerLine) {
    const std::size_t start = detail::checkTextEncoding(text, src);
    DisplacementHistory h;
    int timeCol = -1, dispCol = -1;
    double timeScale = 1.0, dispScale = 1.0;  // header unit -> s, mm
    std::size_t ncols = 0;
    bool header = false;
    // the delimiter from the header line (the first that holds something, or the options'),
    // as the measured importer does
    detail::LineScanner lines(text);
    char delim = ',';
    int at = 1;
    for (std::size_t pos = start; pos < text.size(); ++at) {
        const detail::TextLine l = lines.at(pos);
        pos = l.next;
        const std::string_view line = detail::lineContent(text, l);
        if (line.empty() || (line.front() == '#' && headerLine == 0)) continue;
        if (headerLine > 0 && at < headerLine) continue;
        delim = detail::detectDelimiter(line);
        break;
    }
    detail::forEachCsvRecord(text, start, 1, delim, src, [&](const detail::CsvRecord& r) {
        const int lineNo = r.line;
        if (!header && lineNo < headerLine) return true;  // lines before the header
        if (!header) {
            ncols = r.cells.size();
            // the measured importer's header rules: the mapping, names and units ("time [ms]",
            // "displacement [m]", "disp_mm", "Stroke [mm]")
            const std::vector<std::string> cells(r.cells.begin(), r.cells.end());
            const HeaderRoles roles = readHeaderRoles(
                cells, mapping, {ColumnRole::Time, ColumnRole::Displacement}, src, lineNo);
            for (ColumnRole role : {ColumnRole::Time, ColumnRole::Displacement}) {
                const int i = roles[role];
                if (i < 0) continue;
                const HeaderColumn& hc = roles.read[static_cast<std::size_t>(role)];
                const std::string& cell = cells[static_cast<std::size_t>(i)];
                if (std::isnan(hc.scale))
                    throw InputError(src, lineNo, i + 1, detail::excerpt(cell),
                                     "unknown unit '" + hc.unit + "' for " +
                                         std::string(columnRoleKey(role)) + " (expected " +
                                         unitList(role) + ")");
                const bool isTime = role == ColumnRole::Time;
                (isTime ? timeCol : dispCol) = i;
                (isTime ? timeScale : dispScale) = hc.scale;
                if (!isTime) {
                    h.motion = hc.motion;
                    h.motionColumn = detail::excerpt(cell);
                    h.displacementColumn = i + 1;
                    h.headerLine = lineNo;
                }
            }
            if (timeCol < 0)
                throw InputError(src, lineNo, 0, "time_s",
                                 "header has no time column (expected 'time_s'; --columns "
                                 "time=NAME|NUMBER names one)");
            if (dispCol < 0)
                throw InputError(src, lineNo, 0, "displacement",
                                 "header has no displacement column (expected 'displacement' "
                                 "in mm; --columns displacement=NAME|NUMBER names one)");
            header = true;
            return true;
        }
        if (r.cells.size() != ncols)
            throw InputError(src, lineNo, 0, "",
                             "ragged row: " + std::to_string(r.cells.size()) +
                                 " cells, the header has " + std::to_string(ncols));
        double vals[2];
        const int cols[2] = {timeCol, dispCol};
        for (int k = 0; k < 2; ++k) {
            std::string cell(r.cells[static_cast<std::size_t>(cols[k])]);
            if (delim == ';') std::replace(cell.begin(), cell.end(), ',', '.');  // decimal comma
            if (!cell.empty() && cell[0] == '+') cell.erase(0, 1);
            const char* b = cell.data();
            const char* e = b + cell.size();
            double v = 0.0;
            auto res = std::from_chars(b, e, v);
            if (cell.empty() || res.ec != std::errc() || res.ptr != e)
                throw InputError(src, lineNo, cols[k] + 1, k == 0 ? "time_s" : "displacement",
                                 "not a number: '" + detail::excerpt(cell) + "'");
            if (!std::isfinite(v))
                throw InputError(src, lineNo, cols[k] + 1, k == 0 ? "time_s" : "displacement",
                                 "NaN or infinite value");
            vals[k] = v * (k == 0 ? timeScale : dispScale);
        }
        if (!h.timeS.empty() && !(vals[0] > h.timeS.back()))
            throw InputError(src, lineNo, timeCol + 1, "time_s",
                             "time does not increase (" + formatNumber(vals[0]) + " after " +
                                 formatNumber(h.timeS.back()) + ")");
        h.timeS.push_back(vals[0]);
        h.displacementMm.push_back(vals[1]);
        return true;
    });
    if (!header)
        throw InputError(src, headerLine, 0, "",
                         headerLine > 0
                             ? "the header line is beyond the file's end or blank"
                             : "empty file: expected a header 'time_s,displacement' and rows");
    if (h.timeS.size() < 2)
        throw InputError(src, 0, 0, "",
                         "needs at least 2 data rows, found " + std::to_string(h.timeS.size()));
    return h;
}

DisplacementHistory readDisplacementCsv(const std::string& path, const ColumnMapping& mapping,
                                        int headerLine) {
    return parseDisplacementCsv(readTextFile(path), path, mapping, headerLine);
}

}  // namespace bushing::core
