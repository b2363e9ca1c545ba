#include "bushing/core/design/measured_columns.hpp"

#include <array>

namespace bushing::core {

namespace {

// Each role's key (the design file's and the importer's name of it) and its fields in a
// design file's column mapping and unit overrides (measured/measured.cpp has the roles'
// physical quantities).
struct RoleRow {
    std::string_view key;
    std::string ColumnMapping::*mapping;  // the role's column name
    std::string ColumnUnits::*units;      // its unit override; null: no unit (test ids)
};

constexpr std::array<RoleRow, kColumnRoles.size()> kRoleRows = {{
    {"time", &ColumnMapping::time, &ColumnUnits::time},
    {"displacement", &ColumnMapping::displacement, &ColumnUnits::displacement},
    {"force", &ColumnMapping::force, &ColumnUnits::force},
    {"frequency", &ColumnMapping::frequency, &ColumnUnits::frequency},
    {"amplitude", &ColumnMapping::amplitude, &ColumnUnits::amplitude},
    {"stiffness", &ColumnMapping::stiffness, &ColumnUnits::stiffness},
    {"loss_angle", &ColumnMapping::lossAngle, &ColumnUnits::lossAngle},
    {"test", &ColumnMapping::test, nullptr},
}};  // in ColumnRole order

const RoleRow& roleRow(ColumnRole r) {
    return kRoleRows[static_cast<std::size_t>(r)];
}

}  // namespace

std::string_view columnRoleKey(ColumnRole r) {
    return roleRow(r).key;
}

std::string& ColumnMapping::operator[](ColumnRole r) {
    return this->*roleRow(r).mapping;
}

const std::string& ColumnMapping::operator[](ColumnRole r) const {
    return const_cast<ColumnMapping&>(*this)[r];
}

std::string* ColumnUnits::operator[](ColumnRole r) {
    const auto field = roleRow(r).units;
    return field ? &(this->*field) : nullptr;
}

const std::string* ColumnUnits::operator[](ColumnRole r) const {
    return const_cast<ColumnUnits&>(*this)[r];
}

}  // namespace bushing::core
