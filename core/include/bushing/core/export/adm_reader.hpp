#pragma once
// A reader of .adm text: FIELD fragments as exportFieldStatements writes them, and whole
// datasets (the rig export), by the Adams statement rules.
#include <map>
#include <string>
#include <vector>

namespace bushing::core {

// A statement of an .adm fragment as read back.
struct AdmStatement {
    std::string name;  // upper case, e.g. "FIELD"
    int id = 0;
    int line = 0;                                  // first line
    std::map<std::string, std::string> arguments;  // upper-case key -> raw value text
    std::vector<double> userConstants;             // FUNCTION = USER(...)
};
// Reads statements: NAME/id, continuation lines starting with ',', '!' comments,
// FUNCTION = USER(...) with up to 30 constants, lines of at most 80 characters.
// InputError with line (and column) on any violation.
std::vector<AdmStatement> parseAdm(const std::string& text, const std::string& sourceName);

// A whole dataset (.adm) as read back: the title line, then the statements up to END.
struct AdmDataset {
    std::string title;                     // line 1, as written (Adams reads it as the title)
    std::vector<AdmStatement> statements;  // in file order; the last one is END (id 0)
};
// Reads a complete dataset by the fragment rules above plus what a dataset has: line 1 is
// the title; the statements that take no id (UNITS/, OUTPUT/, ACCGRAV/ ...: id 0); a
// FUNCTION or F1..F8 that is an expression (kept as text, not only USER(...)), which must be
// the last argument or be followed by a backslash; END as the last statement, with nothing
// but comments after it; no NAME/id twice. InputError with line and column otherwise.
AdmDataset parseAdmDataset(const std::string& text, const std::string& sourceName);

}  // namespace bushing::core
