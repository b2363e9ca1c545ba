#pragma once
// The words a measured-data header names a column's role by (internal to the importer):
// the vocabulary of testing-machine and rig software, English and German, in one table
// (column_words.cpp), and how a column's name is read against it.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "bushing/core/design/measured_columns.hpp"

namespace bushing::core::detail {

// The words of a column's name (its unit removed), lower case: split at blanks, '_', '.',
// '-', '/', ':' and camelCase ("axialDisplacement", "LVDTPosition" -> lvdt, position).
std::vector<std::string> nameWords(std::string_view name);

// How strongly a column's name says its role, weakest first.
enum class NameEvidence {
    None,   // no word of the vocabulary: the unit may still say the role
    Other,  // a word naming another quantity (a rate, a strain): no role, not even by unit
    Word,   // a word or compound among others ("Axial Force", "Standardweg", "LVDT")
    Alias,  // the whole name is one of the importer's names ("force", "weg", "t"): the first
            // such column takes the role, as the importer has always read them
};

struct NameReading {
    std::optional<ColumnRole> role;
    NameEvidence evidence = NameEvidence::None;
    // Rotational for the names of angles and torques ("Drehwinkel", "torque"), else Unstated
    MeasuredMotion motion = MeasuredMotion::Unstated;
};

// The role the words of `name` name. Among several vocabulary phrases in one name the
// longest wins ("phase angle" over "angle"), then a whole word over the end of a compound
// ("Phasenwinkel" over "-winkel"), then the last (the head of an English noun phrase:
// "Displacement Amplitude" is an amplitude).
NameReading readName(std::string_view name);

// One row of the vocabulary, for the README's table and its test.
struct RoleWordRow {
    std::string_view phrase;         // lower-case words, blank-separated
    std::optional<ColumnRole> role;  // nullopt: names another quantity
    MeasuredMotion motion;
    // the whole name reads as the role, the first such column taking it (the names the
    // importer read before it read words)
    bool alias;
    bool inNames;  // also read among other words; false: only as the whole name ("t", "x", "id")
    bool head;     // also read as the end of a German compound ("Standard|weg", "Dreh|moment")
};
const std::vector<RoleWordRow>& roleWords();

}  // namespace bushing::core::detail
