# The sources of the FMU's binary, relative to the repository root: the FIESUB library's
# core sources (adams/fiesub_sources.cmake) without its Adams entry points, plus the design
# layer's calibration and validity (the FMU calibrates itself) and the FMU's own files. The
# win64 build (adams/windows) compiles this list; the Linux build links the same members
# from the core's static libraries.
include(${CMAKE_CURRENT_LIST_DIR}/../adams/fiesub_sources.cmake)
set(BUSHING_FMU_BINARY_SOURCES ${BUSHING_FIESUB_SOURCES})
list(REMOVE_ITEM BUSHING_FMU_BINARY_SOURCES adams/fiesub.cpp adams/array_parlist.cpp
     adams/adams_utilities.cpp)
list(APPEND BUSHING_FMU_BINARY_SOURCES
  core/src/design/calibration.cpp
  core/src/design/validity.cpp
  core/src/support/issue.cpp
  fmu/src/fmu_model.cpp
  fmu/src/fmu_binary.cpp
)
