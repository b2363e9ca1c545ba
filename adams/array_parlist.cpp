#include "array_parlist.hpp"

#include <stdexcept>
#include <string>

#include "adams_utilities.hpp"
#include "bushing/core/export/adams.hpp"

namespace bushing::adams {

namespace {
// c_gtaray takes no capacity: room for any ARRAY a par-list can be (a table of
// kMaxTablePoints: 4025 constants) and beyond, so that a user's larger ARRAY is reported
// rather than written past the buffer.
constexpr int kMaxArrayValues = 8192;
static_assert(core::kParListTableHead + 2 * core::kMaxTablePoints < kMaxArrayValues);
}  // namespace

std::vector<double> resolveParList(const double* par, int npar) {
    if (!(npar == 2 && par[0] == core::kParListInArray))
        return std::vector<double>(par, par + (npar > 0 ? npar : 0));
    const double idValue = par[1];
    if (!(idValue >= 1.0 && idValue <= 2147483647.0 && idValue == static_cast<int>(idValue)))
        throw std::runtime_error("USER(2): the ARRAY id must be a positive integer");
    const int id = static_cast<int>(idValue);
    const std::string array = "ARRAY/" + std::to_string(id);
    // (adams_utilities.hpp: the solver's, or a harness executable's export)
    const auto gtaray = adamsUtilities().gtaray;
    if (!gtaray)
        throw std::runtime_error("USER(0, " + std::to_string(id) + ") names " + array +
                                 ", but the Adams utility c_gtaray is not available (the "
                                 "library runs outside Adams)");
    std::vector<double> values(kMaxArrayValues, 0.0);
    int number = 0, istat = 0;
    gtaray(id, values.data(), &number, &istat);
    if (istat != 0)
        throw std::runtime_error(array + " cannot be read (c_gtaray status " +
                                 std::to_string(istat) + "): is it in the dataset?");
    const int most = core::kParListTableHead + 2 * core::kMaxTablePoints;
    if (number <= 0 || number > most)
        throw std::runtime_error(array + " holds " + std::to_string(number) +
                                 " values, a par-list 1 to " + std::to_string(most));
    values.resize(static_cast<std::size_t>(number));
    return values;
}

}  // namespace bushing::adams
