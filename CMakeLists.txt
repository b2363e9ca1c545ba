cmake_minimum_required(VERSION 3.24)
project(BushingDesigner VERSION 0.1.0 LANGUAGES CXX)

# Bushing Designer: calibration-point driven rubber bushing models for MSC Adams.
# core/  : Qt-free numerical library (links Eigen, Ceres, nlohmann_json, libcsv only)
# ui/    : Qt6 widgets + QCustomPlot on top of core
# app/   : main.cpp files only (bushing-cli, bushing-designer)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(BUSHING_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" OFF)
option(BUSHING_BUILD_UI "Build the Qt designer (needs Qt6 and QCustomPlot)" ON)
option(BUSHING_BUILD_TESTS "Build unit tests and benchmarks" ON)

add_library(bushing_warnings INTERFACE)
target_compile_options(bushing_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow
                                                  -Wconversion -Wno-sign-conversion)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  # GCC 12 reports false -Wrestrict positives inside std::string at -O3 (GCC bug 105329).
  target_compile_options(bushing_warnings INTERFACE -Wno-restrict)
endif()
if(BUSHING_WARNINGS_AS_ERRORS)
  target_compile_options(bushing_warnings INTERFACE -Werror)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
# Ceres Solver (Debian libceres-dev): the fit's bounded Levenberg-Marquardt
find_package(Ceres REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)

# Documents install to share/doc/<the Debian package's name> (cmake/packaging.cmake).
set(CMAKE_INSTALL_DOCDIR "share/doc/bushing-designer" CACHE PATH "documentation root")
include(GNUInstallDirs)

add_subdirectory(core)
add_subdirectory(adams)
if(BUSHING_BUILD_UI AND EXISTS "${PROJECT_SOURCE_DIR}/ui/CMakeLists.txt")
  add_subdirectory(ui)
else()
  set(BUSHING_BUILD_UI OFF)
endif()
add_subdirectory(app)
include(cmake/packaging.cmake)

if(BUSHING_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
