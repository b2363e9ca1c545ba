# The FMI 2.0 FMU export (issue 23 point 1): the FMU's binary (bushing_fmu_binary, shipped
# as binaries/linux64/NAME.so) and the exporter (bushing_fmu: writeFmu). Both on the core's
# design, par-list and model layers and the FIESUB library's FIELD evaluator
# (adams/field_instance.hpp, target bushing_field). libzip writes the zip, tinyxml2 the
# XML (Debian libzip-dev, libtinyxml2-dev; scripts/setup.sh installs them).
find_package(PkgConfig)
if(PKG_CONFIG_FOUND)
  pkg_check_modules(LIBZIP IMPORTED_TARGET GLOBAL libzip)
  pkg_check_modules(TINYXML2 IMPORTED_TARGET GLOBAL tinyxml2)
endif()
if(NOT LIBZIP_FOUND OR NOT TINYXML2_FOUND)
  message(STATUS "libzip or tinyxml2 not found (libzip-dev, libtinyxml2-dev; scripts/setup.sh "
                 "installs them): the FMU export is not built")
  return()
endif()

# What the FMU is (variables, value references, the model resource): one definition for the
# binary and the exporter.
add_library(bushing_fmu_model STATIC src/fmu_model.cpp src/fmu_model.hpp)
target_include_directories(bushing_fmu_model PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src
                                                    ${CMAKE_CURRENT_SOURCE_DIR}/fmi2)
target_link_libraries(bushing_fmu_model PUBLIC bushing_core PRIVATE bushing_warnings)
set_target_properties(bushing_fmu_model PROPERTIES POSITION_INDEPENDENT_CODE ON)

# The FMU's binary: the FMI 2.0 functions and nothing else exported.
add_library(bushing_fmu_binary SHARED src/fmu_binary.cpp fmi2/fmi2_api.h)
target_link_libraries(bushing_fmu_binary PRIVATE bushing_fmu_model bushing_field bushing_warnings)
target_compile_definitions(bushing_fmu_binary PRIVATE BUSHING_FMU_BUILD)
target_link_options(bushing_fmu_binary PRIVATE "LINKER:--exclude-libs,ALL")
set_target_properties(bushing_fmu_binary PROPERTIES
  OUTPUT_NAME bushing_fmu PREFIX ""
  C_VISIBILITY_PRESET hidden CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)

# The exporter: writeFmu(design, options, path).
add_library(bushing_fmu STATIC src/fmu_export.cpp include/bushing/fmu/fmu_export.hpp)
target_include_directories(bushing_fmu PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(bushing_fmu PUBLIC bushing_core
                      PRIVATE bushing_fmu_model PkgConfig::LIBZIP PkgConfig::TINYXML2
                              bushing_warnings)
# The binaries the exporter packs: installed (cmake/packaging.cmake) in
# <libdir>/bushing-designer/fmu/{linux64,win64}, found from the running program's bin/
# first; the build tree's next.
set(BUSHING_FMU_INSTALL_DIR "${CMAKE_INSTALL_LIBDIR}/bushing-designer/fmu"
    CACHE INTERNAL "where the FMU's binaries are installed, under the prefix")
file(RELATIVE_PATH _fmu_reldir "/prefix/${CMAKE_INSTALL_BINDIR}"
     "/prefix/${BUSHING_FMU_INSTALL_DIR}")
target_compile_definitions(bushing_fmu PRIVATE
  BUSHING_FMU_LINUX64_BINARY="$<TARGET_FILE:bushing_fmu_binary>"
  BUSHING_FMU_INSTALL_RELDIR="${_fmu_reldir}")
add_dependencies(bushing_fmu bushing_fmu_binary)
if(BUSHING_BUILD_WIN64)  # adams/CMakeLists.txt: the MinGW-w64 build, bushing_fmu.dll included
  target_compile_definitions(bushing_fmu PRIVATE
    BUSHING_FMU_WIN64_BINARY="${BUSHING_WIN64_DIR}/bushing_fmu.dll")
  add_dependencies(bushing_fmu bushing_fiesub_win64)
endif()
