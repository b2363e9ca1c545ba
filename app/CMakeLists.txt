# Executables. bushing-cli's commands (cli/cli.cpp) are the executable's own sources: the
# tool links only the core, as any other front end of it would (and nlohmann_json for its
# --json output; the core keeps its JSON library private).
add_executable(bushing-cli cli/main.cpp cli/cli.cpp cli/cli.hpp)
target_link_libraries(bushing-cli PRIVATE bushing_core nlohmann_json::nlohmann_json bushing_warnings)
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
