#pragma once
// Minimal CSV for the CLI: displacement histories in, results out.
#include <string>
#include <vector>

#include "bushing/core/design/measured_columns.hpp"
#include "bushing/core/support/number_format.hpp"  // formatNumber, for the CSV writers

namespace bushing::core {

struct DisplacementHistory {
    std::vector<double> timeS;
    std::vector<double> displacementMm;  // [mm; a rotational history's deg]
    // what the displacement column's unit or name says it is (motionMismatch tells whether
    // a direction may take it), that column's header cell and its 1-based column, the header's line
    MeasuredMotion motion = MeasuredMotion::Unstated;
    std::string motionColumn;
    int displacementColumn = 0;
    int headerLine = 0;
};

// Reads a CSV with header "time_s,displacement" (',', ';' or tab, detected as the measured
// importer does; RFC 4180 quoting; LF, CRLF or CR line ends; '#' comment lines and a UTF-8 BOM
// tolerated). InputError with file, line and column for a non-numeric cell (quoted in a short
// excerpt), a ragged row, NaN/Inf, non-increasing time, missing columns, fewer than 2 rows,
// UTF-16/32 text or NUL bytes.
// `mapping` (time and displacement) and `headerLine` (1-based; 0: the first line) as in the
// measured importer's ImportOptions.
DisplacementHistory parseDisplacementCsv(const std::string& text, const std::string& sourceName,
                                         const ColumnMapping& mapping = {}, int headerLine = 0);
DisplacementHistory readDisplacementCsv(const std::string& path, const ColumnMapping& mapping = {},
                                        int headerLine = 0);

}  // namespace bushing::core
