# The Adams side of the project, built from the core.
# bushing_field: FieldInstance, one FIELD's evaluator and its accepted-state scheme. A
# static library of its own so that the tests and the fuzz target drive the same code as
# the solver library without dlopen.
add_library(bushing_field STATIC field_instance.cpp field_instance.hpp)
target_include_directories(bushing_field PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(bushing_field PUBLIC bushing_core PRIVATE bushing_warnings)
set_target_properties(bushing_field PROPERTIES POSITION_INDEPENDENT_CODE ON)

# libbushing_fiesub.so: the Adams FIELD user subroutine.
add_library(bushing_fiesub SHARED fiesub.cpp fiesub.h array_parlist.cpp array_parlist.hpp
                                  adams_utilities.cpp adams_utilities.hpp)
target_include_directories(bushing_fiesub PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(bushing_fiesub PRIVATE bushing_field bushing_warnings)
# Export the FIESUB entries only; the core linked in stays private to the library.
target_link_options(bushing_fiesub PRIVATE "LINKER:--exclude-libs,ALL")
set_target_properties(bushing_fiesub PROPERTIES
  C_VISIBILITY_PRESET hidden CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
target_compile_definitions(bushing_fiesub PRIVATE BUSHING_FIESUB_BUILD)  # dllexport on Windows
# ROUTINE = bushing_fiesub::Fiesub (the exporter's default) names the library without the
# lib prefix; the Adams documentation found does not say whether Adams adds one on Linux,
# so the build provides both names: bushing_fiesub.so (what the README's Adams recipe
# writes) as a link to libbushing_fiesub.so (docs/guide.md section 5).
if(NOT WIN32)
  add_custom_command(TARGET bushing_fiesub POST_BUILD
    COMMAND ${CMAKE_COMMAND} -E create_symlink $<TARGET_FILE_NAME:bushing_fiesub>
            ${CMAKE_CURRENT_BINARY_DIR}/bushing_fiesub${CMAKE_SHARED_LIBRARY_SUFFIX}
    VERBATIM)
endif()
# A plug-in that Adams loads by its path, not a system library: its own folder, so that
# the dynamic linker's search path and ldconfig are not involved.
install(TARGETS bushing_fiesub LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/bushing-designer)
install(FILES fiesub.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/bushing)

# bushing_fiesub.dll: the same sources cross-compiled for 64-bit Windows with MinGW-w64
# (Debian g++-mingw-w64-x86-64), a project of its own (adams/windows) configured and built
# with this build; it writes adams/win64/bushing_fiesub.dll and the Wine harness. Off, with
# a note, where the cross compiler is missing.
find_program(BUSHING_MINGW_CXX x86_64-w64-mingw32-g++-posix)
if(BUSHING_MINGW_CXX)
  set(_bushing_win64_default ON)
else()
  set(_bushing_win64_default OFF)
endif()
option(BUSHING_BUILD_WIN64 "Cross-compile the FIESUB library for Windows (MinGW-w64)"
       ${_bushing_win64_default})
if(BUSHING_BUILD_WIN64)
  include(ExternalProject)
  get_target_property(_eigen_include Eigen3::Eigen INTERFACE_INCLUDE_DIRECTORIES)
  list(GET _eigen_include 0 _eigen_include)
  set(BUSHING_WIN64_DIR ${CMAKE_CURRENT_BINARY_DIR}/win64 CACHE INTERNAL "the win64 build")
  ExternalProject_Add(bushing_fiesub_win64
    SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/windows
    BINARY_DIR ${BUSHING_WIN64_DIR}
    CMAKE_ARGS -G Ninja
               -DCMAKE_TOOLCHAIN_FILE=${PROJECT_SOURCE_DIR}/cmake/mingw-w64-x86_64.cmake
               -DCMAKE_BUILD_TYPE=Release
               -DCMAKE_CXX_COMPILER_LAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}
               -DBUSHING_VERSION=${PROJECT_VERSION}
               -DBUSHING_WARNINGS_AS_ERRORS=${BUSHING_WARNINGS_AS_ERRORS}
               -DEIGEN3_INCLUDE_DIR=${_eigen_include}
    BUILD_ALWAYS ON  # its own Ninja decides what is out of date
    INSTALL_COMMAND ""
    BUILD_BYPRODUCTS ${BUSHING_WIN64_DIR}/bushing_fiesub.dll
                     ${BUSHING_WIN64_DIR}/fiesub_wine_harness.exe
                     ${BUSHING_WIN64_DIR}/bushing_fmu.dll ${BUSHING_WIN64_DIR}/fmu_wine_runner.exe
    USES_TERMINAL_BUILD ON)
else()
  message(STATUS "x86_64-w64-mingw32-g++-posix not found (g++-mingw-w64-x86-64): the win64 "
                 "FIESUB library is not built")
endif()
