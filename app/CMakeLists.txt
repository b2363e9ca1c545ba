# Executables. bushing-cli's commands (cli/) are the executable's own sources: the tool
# links only the core, as any other front end of it would, nlohmann_json for its --json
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
install(TARGETS bushing-cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

if(BUSHING_BUILD_UI AND EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/designer/CMakeLists.txt")
  add_subdirectory(designer)
endif()
