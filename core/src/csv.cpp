#include "bushing/core/csv.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>

#include "bushing/core/atomic_file.hpp"
#include "bushing/core/errors.hpp"
#include "bushing/core/measured.hpp"
#include "csv_tokenizer.hpp"
#include "text.hpp"

namespace bushing::core {

namespace {
// "s, ms, min" for an error message.
std::string unitList(ColumnRole r) {
    std::string s;
    for (std::string_view u : columnRoleUnits(r)) s += (s.empty() ? "" : ", ") + std::string(u);
    return s;
}
}  // namespace

std::string formatNumber(double v) {
    char buf[64];
    auto r = std::to_chars(buf, buf + sizeof buf, v);
    return std::string(buf, r.ptr);
}

DisplacementHistory parseDisplacementCsv(const std::string& text, const std::string& src) {
    const std::size_t start = detail::checkTextEncoding(text, src);
    DisplacementHistory h;
    int timeCol = -1, dispCol = -1;
    double timeScale = 1.0, dispScale = 1.0;  // header unit -> s, mm
    std::size_t ncols = 0;
    bool header = false;
    // the delimiter from the first line that holds something, as the measured importer does
    detail::LineScanner lines(text);
    char delim = ',';
    for (std::size_t pos = start; pos < text.size();) {
        const detail::TextLine l = lines.at(pos);
        pos = l.next;
        const std::string_view line = detail::lineContent(text, l);
        if (line.empty() || line.front() == '#') continue;
        delim = detail::detectDelimiter(line);
        break;
    }
    detail::forEachCsvRecord(text, start, 1, delim, src, [&](const detail::CsvRecord& r) {
        const int lineNo = r.line;
        if (!header) {
            ncols = r.cells.size();
            // the measured importer's header rules: aliases and units ("time [ms]",
            // "displacement [m]", "disp_mm")
            for (std::size_t i = 0; i < r.cells.size(); ++i) {
                const std::string cell(r.cells[i]);
                const HeaderColumn hc = readHeaderCell(cell);
                const bool isTime = hc.role == ColumnRole::Time && timeCol < 0;
                const bool isDisp = hc.role == ColumnRole::Displacement && dispCol < 0;
                if (!isTime && !isDisp) continue;
                if (std::isnan(hc.scale))
                    throw InputError(src, lineNo, static_cast<int>(i) + 1, detail::excerpt(cell),
                                     "unknown unit '" + hc.unit + "' for " +
                                         std::string(columnRoleKey(*hc.role)) + " (expected " +
                                         unitList(*hc.role) + ")");
                (isTime ? timeCol : dispCol) = static_cast<int>(i);
                (isTime ? timeScale : dispScale) = hc.scale;
                if (isDisp) {
                    h.motion = hc.motion;
                    h.motionColumn = detail::excerpt(cell);
                    h.displacementColumn = static_cast<int>(i) + 1;
                    h.headerLine = lineNo;
                }
            }
            if (timeCol < 0)
                throw InputError(src, lineNo, 0, "time_s",
                                 "header has no time column (expected 'time_s')");
            if (dispCol < 0)
                throw InputError(
                    src, lineNo, 0, "displacement",
                    "header has no displacement column (expected 'displacement' in mm)");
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
        throw InputError(src, 0, 0, "",
                         "empty file: expected a header 'time_s,displacement' and rows");
    if (h.timeS.size() < 2)
        throw InputError(src, 0, 0, "",
                         "needs at least 2 data rows, found " + std::to_string(h.timeS.size()));
    return h;
}

DisplacementHistory readDisplacementCsv(const std::string& path) {
    return parseDisplacementCsv(readTextFile(path), path);
}

}  // namespace bushing::core
