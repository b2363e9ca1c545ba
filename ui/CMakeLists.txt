# The designer window as a library: presenter, plots and widgets on top of bushing_core.
# app/designer/main.cpp only starts it; tests/ui drive it offscreen.
find_package(Qt6 REQUIRED COMPONENTS Widgets PrintSupport Svg Concurrent)
find_package(QCustomPlotQt6 REQUIRED)

set(CMAKE_AUTOMOC ON)

add_library(bushing_ui STATIC
  include/bushing/ui/adams_export_dialog.hpp
  include/bushing/ui/amplitude_plot.hpp
  include/bushing/ui/application.hpp
  include/bushing/ui/curve_csv.hpp
  include/bushing/ui/desktop_habits.hpp
  include/bushing/ui/datasheet.hpp
  include/bushing/ui/design_presenter.hpp
  include/bushing/ui/direction_selector.hpp
  include/bushing/ui/evaluation.hpp
  include/bushing/ui/evaluation_runner.hpp
  include/bushing/ui/input_catalog.hpp
  include/bushing/ui/input_panel.hpp
  include/bushing/ui/issue_list.hpp
  include/bushing/ui/loop_plot.hpp
  include/bushing/ui/main_window.hpp
  include/bushing/ui/model_summary.hpp
  include/bushing/ui/parameter_row.hpp
  include/bushing/ui/plot_options_bar.hpp
  include/bushing/ui/plot_panel.hpp
  include/bushing/ui/plot_decimation.hpp
  include/bushing/ui/plot_view.hpp
  include/bushing/ui/slider_scale.hpp
  include/bushing/ui/static_curve_plot.hpp
  include/bushing/ui/static_table_editor.hpp
  include/bushing/ui/sweep_plot.hpp
  include/bushing/ui/throttle.hpp
  include/bushing/ui/measured_data.hpp
  include/bushing/ui/measured_overlay.hpp
  include/bushing/ui/measured_import_dialog.hpp
  include/bushing/ui/measured_panel.hpp
  include/bushing/ui/deviation_table_window.hpp
  include/bushing/ui/fit_dialog.hpp
  include/bushing/ui/runin_window.hpp
  src/adams_export_dialog.cpp
  src/amplitude_plot.cpp
  src/application.cpp
  src/curve_csv.cpp
  src/desktop_habits.cpp
  src/datasheet.cpp
  src/design_presenter.cpp
  src/direction_selector.cpp
  src/edit_commands.cpp
  src/edit_commands.hpp
  src/evaluation.cpp
  src/evaluation_runner.cpp
  src/input_catalog.cpp
  src/input_panel.cpp
  src/issue_list.cpp
  src/loop_plot.cpp
  src/main_window.cpp
  src/main_window_static_curve.cpp
  src/model_summary.cpp
  src/parameter_row.cpp
  src/plot_options_bar.cpp
  src/plot_panel.cpp
  src/plot_decimation.cpp
  src/plot_view.cpp
  src/slider_scale.cpp
  src/static_curve_plot.cpp
  src/static_table_editor.cpp
  src/sweep_plot.cpp
  src/throttle.cpp
  src/measured_data.cpp
  src/measured_overlay.cpp
  src/measured_import_dialog.cpp
  src/measured_panel.cpp
  src/deviation_table_window.cpp
  src/fit_dialog.cpp
  src/runin_window.cpp
)
target_include_directories(bushing_ui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
# Help > User's Guide finds the installed guide at <bin>/../<docdir>
target_compile_definitions(bushing_ui PRIVATE BUSHING_INSTALL_DOCDIR="${CMAKE_INSTALL_DOCDIR}")
target_link_libraries(bushing_ui
  PUBLIC bushing_core Qt6::Widgets
  PRIVATE Qt6::PrintSupport Qt6::Svg Qt6::Concurrent QCustomPlotQt6::QCustomPlotQt6 bushing_warnings)
# The window icon, built into the library (the same SVG is installed for the desktop entry).
set(_resources "${PROJECT_SOURCE_DIR}/resources")
qt_add_resources(bushing_ui bushing_ui_icons
  PREFIX "/"
  BASE "${_resources}"
  FILES "${_resources}/bushing-designer.svg")

# Export > FMU writes the FMU with the FMU export (fmu/), where the build has it
if(TARGET bushing_fmu)
  target_link_libraries(bushing_ui PRIVATE bushing_fmu)
  target_compile_definitions(bushing_ui PRIVATE BUSHING_UI_FMU=1)
endif()
