# UI tests: GoogleTest inside a QApplication (offscreen), see main.cpp.
find_package(Qt6 REQUIRED COMPONENTS Widgets Test)
find_package(QCustomPlotQt6 REQUIRED)

add_executable(ui_tests
  main.cpp
  ui_test_support.hpp
  slider_scale_test.cpp
  input_catalog_test.cpp
  evaluation_test.cpp
  evaluation_runner_test.cpp
  design_presenter_test.cpp
  directions_test.cpp
  curve_csv_test.cpp
  plot_view_test.cpp
  plot_decimation_test.cpp
  plot_options_bar_test.cpp
  adams_export_dialog_test.cpp
  main_window_test.cpp
  ui_structure_test.cpp
  measured_data_test.cpp
  measured_import_forms_test.cpp
  fit_dialog_test.cpp
  plot_directions_test.cpp
  desktop_habits_test.cpp
  runin_window_test.cpp
  throttle_test.cpp
  issue_units_test.cpp
  datasheet_export_test.cpp
  data_and_habits_test.cpp
  datasheet_test.cpp
  static_curve_table_test.cpp
)
set_target_properties(ui_tests PROPERTIES AUTOMOC ON)
target_link_libraries(ui_tests PRIVATE bushing_ui bushing_warnings GTest::gtest Qt6::Test)
# the datasheet read back with poppler's pdftotext (tests/pdf_text.hpp)
target_include_directories(ui_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(ui_tests PRIVATE
  BUSHING_UI_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  BUSHING_UI_SHOT_DIR="${CMAKE_CURRENT_BINARY_DIR}/screenshots"
  BUSHING_CLI_PATH="$<TARGET_FILE:bushing-cli>")
# curve_csv_test runs the CLI's export next to the designer's
add_dependencies(ui_tests bushing-cli)
# Export > FMU, where the build has the FMU export; the test reads the zip with libzip
if(TARGET bushing_fmu)
  target_sources(ui_tests PRIVATE fmu_export_test.cpp)
  target_link_libraries(ui_tests PRIVATE PkgConfig::LIBZIP)
endif()
gtest_discover_tests(ui_tests DISCOVERY_TIMEOUT 120
  PROPERTIES LABELS ui ENVIRONMENT QT_QPA_PLATFORM=offscreen)

# The read-only-folder save means nothing to root: run it again as nobody when the suite
# runs as root (tests/hardening/run_unprivileged.sh).
add_test(NAME ui_permissions_unprivileged
  COMMAND sh ${PROJECT_SOURCE_DIR}/tests/hardening/run_unprivileged.sh $<TARGET_FILE:ui_tests>
          "--gtest_filter=DesignFiles.SavingIntoAReadOnlyFolderFailsAndKeepsThePreviousFile")
set_tests_properties(ui_permissions_unprivileged PROPERTIES LABELS ui
  ENVIRONMENT "QT_QPA_PLATFORM=offscreen;XDG_RUNTIME_DIR=/tmp"
  FAIL_REGULAR_EXPRESSION "SKIPPED \\]|FAILED")
