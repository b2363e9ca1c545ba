// A file of the model layer that includes the fit (a layer above it): the layering check
// must refuse it (ctest core.layering_refuses_upward_includes). Not compiled.
#include "bushing/core/fit/fit.hpp"
#include "bushing/core/model/model.hpp"
#include "bushing/core/support/units.hpp"
