#pragma once
// Minimal CSV for the CLI: displacement histories in, results out.
#include <string>
#include <vector>

namespace bushing::core {

struct DisplacementHistory {
    std::vector<double> timeS;
    std::vector<double> displacementMm;
};

// Reads a CSV with header "time_s,displacement" (',', ';' or tab, detected as the measured
// importer does; '#' comment lines and a UTF-8 BOM tolerated). InputError with file, line and
// column for a non-numeric cell, a ragged row, NaN/Inf, non-increasing time, missing columns, or
// fewer than 2 rows.
DisplacementHistory parseDisplacementCsv(const std::string& text, const std::string& sourceName);
DisplacementHistory readDisplacementCsv(const std::string& path);

// Shortest text that reads back to the same double ("%.17g" trimmed).
std::string formatNumber(double v);

}  // namespace bushing::core
