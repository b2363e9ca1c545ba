# The win64 build of the FIESUB library: bushing_fiesub.dll from the same sources as the
# Linux library (adams/fiesub_sources.cmake), cross-compiled with MinGW-w64, and the
# harness that runs it under Wine (tests/adams/windows); likewise the FMU's binary
# bushing_fmu.dll (fmu/fmu_binary_sources.cmake) and its runner (tests/fmu/windows). A project of its own, configured
# by the main build (adams/CMakeLists.txt, ExternalProject) with the toolchain file
# cmake/mingw-w64-x86_64.cmake:
#   cmake -S adams/windows -B build-win64 -DCMAKE_TOOLCHAIN_FILE=cmake/mingw-w64-x86_64.cmake
#         -DBUSHING_VERSION=0.1.0 -DEIGEN3_INCLUDE_DIR=/usr/include/eigen3
cmake_minimum_required(VERSION 3.24)
project(BushingFiesubWin64 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

get_filename_component(BUSHING_SOURCE_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../.." ABSOLUTE)
set(BUSHING_VERSION "" CACHE STRING "the project's version (the main build passes it)")
set(EIGEN3_INCLUDE_DIR "/usr/include/eigen3" CACHE PATH
    "Eigen's headers (header-only: the host's serve the cross build)")
option(BUSHING_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" OFF)
if(NOT BUSHING_VERSION)
  message(FATAL_ERROR "BUSHING_VERSION is not set (the main build passes PROJECT_VERSION)")
endif()
if(NOT EXISTS "${EIGEN3_INCLUDE_DIR}/Eigen/Dense")
  message(FATAL_ERROR "Eigen not found in EIGEN3_INCLUDE_DIR=${EIGEN3_INCLUDE_DIR}")
endif()
include(${BUSHING_SOURCE_DIR}/cmake/warnings.cmake)
include(${BUSHING_SOURCE_DIR}/adams/fiesub_sources.cmake)

list(TRANSFORM BUSHING_FIESUB_SOURCES PREPEND "${BUSHING_SOURCE_DIR}/")
add_library(bushing_fiesub SHARED ${BUSHING_FIESUB_SOURCES})
# bushing_fiesub.dll, the name ROUTINE = bushing_fiesub::Fiesub gives (no lib prefix), and
# no import library: a solver loads it by name.
set_target_properties(bushing_fiesub PROPERTIES PREFIX "" IMPORT_PREFIX "")
target_include_directories(bushing_fiesub PRIVATE ${BUSHING_SOURCE_DIR}/adams
                           ${BUSHING_SOURCE_DIR}/core/include ${BUSHING_SOURCE_DIR}/core/src)
target_include_directories(bushing_fiesub SYSTEM PRIVATE ${EIGEN3_INCLUDE_DIR})
# BUSHING_FIESUB_BUILD: fiesub.h declares the entry points __declspec(dllexport), and only
# they are exported (a DLL with any dllexport exports nothing else of its own).
target_compile_definitions(bushing_fiesub PRIVATE BUSHING_FIESUB_BUILD
                           BUSHING_VERSION="${BUSHING_VERSION}")
target_link_libraries(bushing_fiesub PRIVATE bushing_warnings)
# -static: libgcc, libstdc++ and winpthreads linked in, so the DLL imports from Windows
# system DLLs only; --exclude-libs keeps the runtime archives' own exports out of it.
target_link_options(bushing_fiesub PRIVATE -static "LINKER:--exclude-libs,ALL")

# binaries/win64/NAME.dll of the FMU export (fmu/): the FMI 2.0 functions and nothing else.
include(${BUSHING_SOURCE_DIR}/fmu/fmu_binary_sources.cmake)
list(TRANSFORM BUSHING_FMU_BINARY_SOURCES PREPEND "${BUSHING_SOURCE_DIR}/")
add_library(bushing_fmu SHARED ${BUSHING_FMU_BINARY_SOURCES})
set_target_properties(bushing_fmu PROPERTIES PREFIX "" IMPORT_PREFIX "")
target_include_directories(bushing_fmu PRIVATE ${BUSHING_SOURCE_DIR}/adams
                           ${BUSHING_SOURCE_DIR}/fmu/src ${BUSHING_SOURCE_DIR}/fmu/fmi2
                           ${BUSHING_SOURCE_DIR}/core/include ${BUSHING_SOURCE_DIR}/core/src)
target_include_directories(bushing_fmu SYSTEM PRIVATE ${EIGEN3_INCLUDE_DIR})
target_compile_definitions(bushing_fmu PRIVATE BUSHING_FMU_BUILD
                           BUSHING_VERSION="${BUSHING_VERSION}")
target_link_libraries(bushing_fmu PRIVATE bushing_warnings)
target_link_options(bushing_fmu PRIVATE -static "LINKER:--exclude-libs,ALL")

# The FMU's Co-Simulation runner (tests/fmu/windows): loads the FMU's DLL under Wine.
add_executable(fmu_wine_runner ${BUSHING_SOURCE_DIR}/tests/fmu/windows/fmu_wine_runner.cpp)
target_include_directories(fmu_wine_runner PRIVATE ${BUSHING_SOURCE_DIR}/fmu/fmi2)
target_link_libraries(fmu_wine_runner PRIVATE bushing_warnings)
target_link_options(fmu_wine_runner PRIVATE -static)

# The harness (tests/adams/windows): loads the DLL with LoadLibrary, as Adams does.
add_executable(fiesub_wine_harness
               ${BUSHING_SOURCE_DIR}/tests/adams/windows/fiesub_wine_harness.cpp)
target_include_directories(fiesub_wine_harness PRIVATE ${BUSHING_SOURCE_DIR}/adams)
target_link_libraries(fiesub_wine_harness PRIVATE bushing_warnings)
target_link_options(fiesub_wine_harness PRIVATE -static)
add_dependencies(fiesub_wine_harness bushing_fiesub)
