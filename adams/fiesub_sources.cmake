# The sources of the FIESUB library, relative to the repository root: the adams/ files and
# the core files their entry points reach (the par-list decoder and the model; no design
# file, CSV, fitting or JSON code). One list: the Windows build (adams/windows) compiles
# it, and tests/adams/library_recipe_test.sh checks that the README's Adams recipe names
# these files and no others. (The Linux CMake build links the same code from the core's
# static libraries, where the linker takes these members and no others.)
set(BUSHING_FIESUB_SOURCES
  adams/fiesub.cpp
  adams/field_instance.cpp
  adams/array_parlist.cpp
  adams/adams_utilities.cpp
  core/src/support/errors.cpp
  core/src/support/number_format.cpp
  core/src/model/berg_friction.cpp
  core/src/model/direction.cpp
  core/src/model/elastic.cpp
  core/src/model/hydro.cpp
  core/src/model/model.cpp
  core/src/model/nnls.cpp
  core/src/model/spring_pot.cpp
  core/src/model/viscous.cpp
  core/src/design/direction_design.cpp
  core/src/design/inputs.cpp
  core/src/export/par_list.cpp
)
