# The numerical core, one static library per folder of core/src (README, "The tree").
# No Qt here: the build links nothing from Qt, and the test CoreIsQtFree fails if any file
# under core/ includes a Qt header.
#
# The layers, lowest first, and what each may use. This table is the layering: each
# folder's library links only the layers named here, and cmake/check_layers.cmake (run by
# every build and by the ctest core.layering) fails on an #include of any other folder.
set(BUSHING_CORE_LAYERS support model design measured evaluation fit export)
set(BUSHING_LAYER_USES_support "")
set(BUSHING_LAYER_USES_model support)
set(BUSHING_LAYER_USES_design model support)
set(BUSHING_LAYER_USES_measured design model support)
set(BUSHING_LAYER_USES_evaluation measured design model support)
set(BUSHING_LAYER_USES_fit measured design model support)
set(BUSHING_LAYER_USES_export evaluation measured design model support)

set(_layer_args "")
foreach(_layer IN LISTS BUSHING_CORE_LAYERS)
  list(JOIN BUSHING_LAYER_USES_${_layer} "," _uses)
  list(APPEND _layer_args "-DUSES_${_layer}=${_uses}")
endforeach()
list(JOIN BUSHING_CORE_LAYERS "," _layers)
# The check's layer arguments; tests/CMakeLists.txt runs it on the core and on a tree that
# breaks the layering.
set(BUSHING_CHECK_LAYERS_ARGS -DLAYERS=${_layers} ${_layer_args}
    CACHE INTERNAL "the core's layering table for cmake/check_layers.cmake")
add_custom_target(bushing_core_layering ALL
                  COMMAND ${CMAKE_COMMAND} -DCORE_DIR=${CMAKE_CURRENT_SOURCE_DIR}
                          ${BUSHING_CHECK_LAYERS_ARGS} -P ${PROJECT_SOURCE_DIR}/cmake/check_layers.cmake
                  COMMENT "Checking the core's layering (core/CMakeLists.txt)" VERBATIM)

# libcsv (Debian libcsv-dev) tokenises the CSV readers' input (RFC 4180 quoting); it ships
# no CMake or pkg-config file.
find_path(LIBCSV_INCLUDE_DIR csv.h)
find_library(LIBCSV_LIBRARY NAMES csv)
if(NOT LIBCSV_INCLUDE_DIR OR NOT LIBCSV_LIBRARY)
  message(FATAL_ERROR "libcsv not found (header csv.h, library csv): install the Debian "
                      "package libcsv-dev (scripts/setup.sh installs it)")
endif()

# The third-party libraries are each layer's own business: no public header includes them
# (tests/core/boundary_test.cpp checks), so a consumer links only bushing_core.
set(BUSHING_CORE_LAYER_TARGETS "")
foreach(_layer IN LISTS BUSHING_CORE_LAYERS)
  file(GLOB _sources CONFIGURE_DEPENDS src/${_layer}/*.cpp)
  file(GLOB _headers CONFIGURE_DEPENDS src/${_layer}/*.hpp include/bushing/core/${_layer}/*.hpp)
  add_library(bushing_${_layer} STATIC ${_sources} ${_headers})
  target_include_directories(bushing_${_layer} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                             PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
  set(_uses "")
  foreach(_lower IN LISTS BUSHING_LAYER_USES_${_layer})
    list(APPEND _uses bushing_${_lower})
  endforeach()
  target_link_libraries(bushing_${_layer} PUBLIC ${_uses} PRIVATE bushing_warnings)
  target_compile_definitions(bushing_${_layer} PUBLIC BUSHING_VERSION="${PROJECT_VERSION}")
  set_target_properties(bushing_${_layer} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  add_dependencies(bushing_${_layer} bushing_core_layering)
  list(APPEND BUSHING_CORE_LAYER_TARGETS bushing_${_layer})
endforeach()
set(BUSHING_CORE_LAYER_TARGETS ${BUSHING_CORE_LAYER_TARGETS} PARENT_SCOPE)

target_include_directories(bushing_support SYSTEM PRIVATE ${LIBCSV_INCLUDE_DIR})
target_link_libraries(bushing_support PRIVATE ${LIBCSV_LIBRARY})
target_link_libraries(bushing_model PRIVATE Eigen3::Eigen)
target_link_libraries(bushing_design PRIVATE nlohmann_json::nlohmann_json)
target_link_libraries(bushing_fit PRIVATE Eigen3::Eigen Ceres::ceres)

# The default design is built into the library so `bushing-cli new` and the designer
# work from any install location.
set(_default_design "${PROJECT_SOURCE_DIR}/resources/default_design.json")
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${_default_design}")
file(READ "${_default_design}" DEFAULT_DESIGN_JSON)
configure_file(src/design/default_design_json.hpp.in
               "${CMAKE_CURRENT_BINARY_DIR}/generated/default_design_json.hpp" @ONLY)
target_include_directories(bushing_design PRIVATE "${CMAKE_CURRENT_BINARY_DIR}/generated")

# The whole core, for its consumers (ui, app, adams, tests).
add_library(bushing_core INTERFACE)
target_link_libraries(bushing_core INTERFACE ${BUSHING_CORE_LAYER_TARGETS})
