// Includes of its own folder, a layer below, and a private header of its own: allowed.
#include "bushing/core/model/simulation.hpp"
#include "bushing/core/support/errors.hpp"
#include "nnls.hpp"
