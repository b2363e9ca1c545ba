# Executables. bushing-cli's commands (cli/) are the executable's own sources: the tool
# links the core, as any other front end of it would, the UI library for the datasheet
# only (below), nlohmann_json for its --json
# output (the core keeps its JSON library private) and CLI11 (header-only) for parsing and
# help. cli.cpp builds the parser and the help from the commands' rows (command.hpp); one
# file per group of commands, support.cpp what they share.
find_package(CLI11 CONFIG REQUIRED)
add_executable(bushing-cli
  cli/main.cpp
  cli/cli.cpp cli/cli.hpp
  cli/command.hpp
  cli/support.cpp cli/support.hpp
  cli/design_commands.cpp
  cli/simulate_commands.cpp
  cli/export_command.cpp
  cli/measured_commands.cpp
  cli/synthesize_command.cpp
  cli/datasheet_command.cpp)
target_link_libraries(bushing-cli PRIVATE bushing_core nlohmann_json::nlohmann_json CLI11::CLI11
                                          bushing_warnings)
# `export --format fmu` writes the FMU with the FMU library (fmu/)
target_link_libraries(bushing-cli PRIVATE bushing_fmu)
# `datasheet` draws the sheet with the designer's plots (bushing_ui, offscreen); a build
# without the UI has no datasheet command.
if(TARGET bushing_ui)
  find_package(Qt6 REQUIRED COMPONENTS Widgets)
  target_link_libraries(bushing-cli PRIVATE bushing_ui)
  target_compile_definitions(bushing-cli PRIVATE BUSHING_CLI_DATASHEET=1)
endif()
install(TARGETS bushing-cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

if(BUSHING_BUILD_UI AND EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/designer/CMakeLists.txt")
  add_subdirectory(designer)
endif()
