#pragma once
// MSC Adams export, the whole of it: the FIELD par-list, the .adm fragment that carries it,
// a reader of such text, the single-bushing rig, and the Adams/Car .bus property file. A
// consumer that needs one of them includes its own header.
#include "bushing/core/export/adm_reader.hpp"
#include "bushing/core/export/bus_export.hpp"
#include "bushing/core/export/field_export.hpp"
#include "bushing/core/export/par_list.hpp"
#include "bushing/core/export/rig_export.hpp"
