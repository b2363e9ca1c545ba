# The numerical core. No Qt here: the build links nothing from Qt, and the test
# CoreIsQtFree fails if any file under core/ includes a Qt header.
add_library(bushing_core
  src/elastic.cpp
  src/berg_friction.cpp
  src/viscous.cpp
  src/spring_pot.cpp
  src/nnls.cpp
  src/model.cpp
  src/harmonic.cpp
  src/simulation.cpp
  src/calibration.cpp
  src/validity.cpp
  src/issue.cpp
  src/inputs.cpp
  src/direction.cpp
  src/direction_design.cpp
  src/design.cpp
  src/csv.cpp
  src/csv_tokenizer.cpp
  src/atomic_file.cpp
  src/adams.cpp
  src/curves.cpp
  src/evaluation.cpp
  src/measured.cpp
  src/column_words.cpp
  src/measured_analysis.cpp
  src/start_design.cpp
  src/fit.cpp
  src/synthetic.cpp
  src/hydro.cpp
  src/runin.cpp
  src/datasheet.cpp
  src/display_number.cpp
  src/direction_text.cpp
)
target_include_directories(bushing_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
# The third-party libraries are the core's own business: no public header includes them
# (tests/core/boundary_test.cpp checks), so a consumer links only bushing_core.
# libcsv (Debian libcsv-dev) tokenises the CSV readers' input (RFC 4180 quoting); it ships
# no CMake or pkg-config file.
find_path(LIBCSV_INCLUDE_DIR csv.h)
find_library(LIBCSV_LIBRARY NAMES csv)
if(NOT LIBCSV_INCLUDE_DIR OR NOT LIBCSV_LIBRARY)
  message(FATAL_ERROR "libcsv not found (header csv.h, library csv): install the Debian "
                      "package libcsv-dev (scripts/setup.sh installs it)")
endif()
target_include_directories(bushing_core SYSTEM PRIVATE ${LIBCSV_INCLUDE_DIR})
target_link_libraries(bushing_core
  PRIVATE Eigen3::Eigen nlohmann_json::nlohmann_json Ceres::ceres ${LIBCSV_LIBRARY} bushing_warnings)
target_compile_definitions(bushing_core PUBLIC BUSHING_VERSION="${PROJECT_VERSION}")
set_target_properties(bushing_core PROPERTIES POSITION_INDEPENDENT_CODE ON)

# The default design is built into the library so `bushing-cli new` and the designer
# work from any install location.
set(_default_design "${PROJECT_SOURCE_DIR}/resources/default_design.json")
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${_default_design}")
file(READ "${_default_design}" DEFAULT_DESIGN_JSON)
configure_file(src/default_design_json.hpp.in
               "${CMAKE_CURRENT_BINARY_DIR}/generated/default_design_json.hpp" @ONLY)
target_include_directories(bushing_core PRIVATE "${CMAKE_CURRENT_BINARY_DIR}/generated")
