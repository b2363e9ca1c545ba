find_package(GTest REQUIRED)
# GSL: an independent Steffen interpolation to check the elastic table's (tests only; the
# product links no GSL)
find_package(GSL REQUIRED)
include(GoogleTest)

add_executable(core_tests
  core/test_support.hpp
  core/structure_test.cpp
  core/boundary_test.cpp
  core/support/support_test.cpp
  core/design/calibration_test.cpp
  core/design/design_test.cpp
  core/design/input_origin_test.cpp
  core/design/inputs_test.cpp
  core/design/validity_test.cpp
  core/evaluation/runin_test.cpp
  core/export/datasheet_test.cpp
  core/export/family_test.cpp
  core/export/solver_conditions_test.cpp
  core/export/variable_frequency_test.cpp
  core/fit/fit_recovery_test.cpp
  core/fit/fit_test.cpp
  core/fit/start_design_test.cpp
  core/measured/csv_test.cpp
  core/measured/measured_designer_support_test.cpp
  core/measured/measured_fast_path_test.cpp
  core/measured/measured_forms_test.cpp
  core/measured/measured_header_corpus_test.cpp
  core/measured/measured_repeated_time_test.cpp
  core/measured/measured_rotational_test.cpp
  core/measured/measured_test.cpp
  core/measured/static_curve_import_test.cpp
  core/model/berg_friction_test.cpp
  core/model/elastic_test.cpp
  core/model/elastic_kinds_test.cpp
  core/model/harmonic_recurrence_test.cpp
  core/model/harmonic_test.cpp
  core/model/spring_pot_test.cpp
  core/model/viscous_test.cpp
)
# bushing_field: family and variable-frequency tests run the FIESUB evaluator directly;
# nlohmann_json: design tests read the written JSON (the core keeps its copy private).
target_link_libraries(core_tests PRIVATE bushing_core bushing_field nlohmann_json::nlohmann_json
                                         GSL::gsl bushing_warnings GTest::gtest_main)
target_compile_definitions(core_tests PRIVATE BUSHING_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# Some tests read the core's internal headers (core/src: the decimal parser, the tokenizer).
# The tests of each core folder are in the folder of the same name under tests/core.
target_include_directories(core_tests PRIVATE ${PROJECT_SOURCE_DIR}/core/src
                                              ${CMAKE_CURRENT_SOURCE_DIR}/core)
gtest_discover_tests(core_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS core)
# The core's layering (core/CMakeLists.txt has the table; every build runs it as well).
add_test(NAME core.layering
         COMMAND ${CMAKE_COMMAND} -DCORE_DIR=${PROJECT_SOURCE_DIR}/core ${BUSHING_CHECK_LAYERS_ARGS}
                 -P ${PROJECT_SOURCE_DIR}/cmake/check_layers.cmake)
# ... and the check refuses an upward include (a model file including the fit) and a loose file
add_test(NAME core.layering_refuses_upward_includes
         COMMAND ${CMAKE_COMMAND} -DCORE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/core/layering_fixture
                 ${BUSHING_CHECK_LAYERS_ARGS} -P ${PROJECT_SOURCE_DIR}/cmake/check_layers.cmake)
set_tests_properties(core.layering PROPERTIES LABELS core)
set_tests_properties(core.layering_refuses_upward_includes PROPERTIES LABELS core
  PASS_REGULAR_EXPRESSION "src/model/upward[.]cpp: includes bushing/core/fit/fit[.]hpp: the model layer may use support, not fit.*include/bushing/core/loose[.]hpp: outside every folder|include/bushing/core/loose[.]hpp: outside every folder.*src/model/upward[.]cpp: includes bushing/core/fit/fit[.]hpp: the model layer may use support, not fit")

add_executable(cli_tests cli/cli_test.cpp cli/cli_rig_test.cpp cli/cli_import_test.cpp)
# `datasheet` is drawn by the UI library: a build without it has no datasheet to test
if(TARGET bushing_ui)
  target_sources(cli_tests PRIVATE cli/datasheet_cli_test.cpp)
  target_compile_definitions(cli_tests PRIVATE BUSHING_CLI_DATASHEET=1)
endif()
target_link_libraries(cli_tests PRIVATE bushing_core nlohmann_json::nlohmann_json bushing_warnings
                                        GTest::gtest_main)
target_compile_definitions(cli_tests PRIVATE
  BUSHING_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  BUSHING_CLI_PATH="$<TARGET_FILE:bushing-cli>")
add_dependencies(cli_tests bushing-cli)
# the datasheet read back with poppler's pdftotext (tests/pdf_text.hpp)
target_include_directories(cli_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
gtest_discover_tests(cli_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS cli)

# Every CSV the CLI writes, read by Python's csv module (and pandas where installed): the
# header's names and units, no comment line.
# The distribution's interpreter first (scripts/setup.sh installs python3-pandas for it),
# not one a version manager puts first on the PATH.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME cli_csv.OutputsReadByPython
           COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/cli/csv_outputs_test.py
                   $<TARGET_FILE:bushing-cli> ${CMAKE_CURRENT_BINARY_DIR}/cli_csv_outputs)
  set_tests_properties(cli_csv.OutputsReadByPython PROPERTIES LABELS cli)
  # export --format fmu: the zip's entries and refusals (Python's zipfile reads it)
  add_test(NAME cli.export_fmu
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/export_fmu_test.sh $<TARGET_FILE:bushing-cli>
                   ${Python3_EXECUTABLE} $<IF:$<TARGET_EXISTS:bushing_ui>,1,0>)
  set_tests_properties(cli.export_fmu PROPERTIES LABELS "cli;fmu")
else()
  message(STATUS "Python 3 not found: the CLI's CSV outputs are not read back by Python")
endif()

# help2man makes a sensible man page of bushing-cli's help (skipped without help2man).
add_test(NAME cli_help.Help2manMakesTheManPage
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli/help2man_test.sh $<TARGET_FILE:bushing-cli>
                 ${CMAKE_CURRENT_BINARY_DIR}/cli_help2man)
set_tests_properties(cli_help.Help2manMakesTheManPage PROPERTIES LABELS cli SKIP_RETURN_CODE 77)

add_subdirectory(bench)
if(BUSHING_BUILD_UI AND EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/ui/CMakeLists.txt")
  add_subdirectory(ui)
endif()

add_executable(adams_tests adams/adams_export_test.cpp adams/adams_rig_test.cpp
                           adams/array_parlist_test.cpp adams/fiesub_harness_test.cpp
                           adams/fiesub_kernel_test.cpp adams/elastic_kinds_export_test.cpp)
# exports the test's c_gtaray to the dlopen'ed library, as the Adams solver exports its utilities
set_target_properties(adams_tests PROPERTIES ENABLE_EXPORTS ON)
# The harness is a pure dlopen client of the FIESUB library, as a solver is.
target_link_libraries(adams_tests PRIVATE bushing_core bushing_warnings GTest::gtest_main ${CMAKE_DL_LIBS})
add_dependencies(adams_tests bushing_fiesub)
target_include_directories(adams_tests PRIVATE ${PROJECT_SOURCE_DIR}/adams)
target_compile_definitions(adams_tests PRIVATE
  BUSHING_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  BUSHING_FIESUB_PATH="$<TARGET_FILE:bushing_fiesub>")
gtest_discover_tests(adams_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS adams)
# The FIESUB library with a table's SPLINE read through c_akispl, which this executable
# exports beside c_gtaray (its own process: the library binds the utilities once)
add_executable(adams_spline_tests adams/fiesub_spline_test.cpp)
set_target_properties(adams_spline_tests PROPERTIES ENABLE_EXPORTS ON)
target_link_libraries(adams_spline_tests PRIVATE bushing_core bushing_warnings GTest::gtest_main
                                                 ${CMAKE_DL_LIBS})
add_dependencies(adams_spline_tests bushing_fiesub)
target_include_directories(adams_spline_tests PRIVATE ${PROJECT_SOURCE_DIR}/adams)
target_compile_definitions(adams_spline_tests PRIVATE
  BUSHING_FIESUB_PATH="$<TARGET_FILE:bushing_fiesub>")
gtest_discover_tests(adams_spline_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS adams)
add_subdirectory(adams)  # the README's Adams library recipe (needs bushing_fiesub built)

# The FIESUB evaluator (the library's and the FMU's step) on a solver's time grid: the step
# coefficients keyed to a tolerance equal fresh ones to 1e-12 of peak (issue 23 point 5).
add_executable(fiesub_time_grid_tests adams/fiesub_time_grid_test.cpp)
target_link_libraries(fiesub_time_grid_tests PRIVATE bushing_core bushing_field bushing_warnings
                                                     GTest::gtest_main)
gtest_discover_tests(fiesub_time_grid_tests TEST_PREFIX fiesub.time_grid. DISCOVERY_TIMEOUT 60
                     PROPERTIES LABELS adams)

# FIESUB from several threads (dlopen, as a solver); scripts/setup.sh also builds and runs
# it under ThreadSanitizer.
find_package(Threads REQUIRED)
add_executable(fiesub_thread_tests adams/fiesub_threads_test.cpp)
target_link_libraries(fiesub_thread_tests PRIVATE bushing_core bushing_warnings GTest::gtest_main
                                                  Threads::Threads ${CMAKE_DL_LIBS})
add_dependencies(fiesub_thread_tests bushing_fiesub)
target_include_directories(fiesub_thread_tests PRIVATE ${PROJECT_SOURCE_DIR}/adams)
target_compile_definitions(fiesub_thread_tests PRIVATE
  BUSHING_FIESUB_PATH="$<TARGET_FILE:bushing_fiesub>")
gtest_discover_tests(fiesub_thread_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "adams;threads")

# A real integrator: SUNDIALS IDA (Debian libsundials-dev, installed by scripts/setup.sh)
# drives the dlopen'ed FIESUB library. Skipped with a note when SUNDIALS is missing.
find_path(SUNDIALS_IDA_INCLUDE_DIR ida/ida.h)
find_library(SUNDIALS_IDA_LIBRARY sundials_ida)
find_library(SUNDIALS_NVECSERIAL_LIBRARY sundials_nvecserial)
if(SUNDIALS_IDA_INCLUDE_DIR AND SUNDIALS_IDA_LIBRARY AND SUNDIALS_NVECSERIAL_LIBRARY)
  add_executable(fiesub_ida_tests adams/fiesub_ida_test.cpp)
  target_include_directories(fiesub_ida_tests PRIVATE ${PROJECT_SOURCE_DIR}/adams
                                                      ${SUNDIALS_IDA_INCLUDE_DIR})
  target_link_libraries(fiesub_ida_tests PRIVATE bushing_core bushing_warnings GTest::gtest_main
                        ${SUNDIALS_IDA_LIBRARY} ${SUNDIALS_NVECSERIAL_LIBRARY} ${CMAKE_DL_LIBS})
  add_dependencies(fiesub_ida_tests bushing_fiesub)
  target_compile_definitions(fiesub_ida_tests PRIVATE
    BUSHING_FIESUB_PATH="$<TARGET_FILE:bushing_fiesub>")
  gtest_discover_tests(fiesub_ida_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "adams;ida")
else()
  message(STATUS "SUNDIALS IDA not found (libsundials-dev): the IDA harness is not built")
endif()

if(TARGET bushing_fmu)
  add_subdirectory(fmu)  # the FMU export's host harness
endif()

# Hardening (fuzz targets, soak tests): its own CMakeLists.
if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/hardening/CMakeLists.txt")
  add_subdirectory(hardening)
endif()

# The .deb: built by cpack, unpacked into a temporary root and run from there, lintian-clean.
if(BUSHING_BUILD_UI)
  add_test(NAME package.deb
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/package/package_test.sh ${PROJECT_BINARY_DIR}
                   ${PROJECT_VERSION} $<TARGET_EXISTS:bushing_fmu>
                   $<BOOL:${BUSHING_BUILD_WIN64}>)
  set_tests_properties(package.deb PROPERTIES LABELS package TIMEOUT 600 RUN_SERIAL ON)
endif()
