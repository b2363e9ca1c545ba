# The designer executable: main.cpp only; the window is bushing_ui.
# Qt's imported targets are directory scoped: find them here too.
find_package(Qt6 REQUIRED COMPONENTS Widgets)

add_executable(bushing-designer main.cpp)
target_link_libraries(bushing-designer PRIVATE bushing_ui bushing_warnings)

install(TARGETS bushing-designer RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES "${PROJECT_SOURCE_DIR}/resources/bushing-designer.desktop"
        DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
install(FILES "${PROJECT_SOURCE_DIR}/resources/bushing-designer.svg"
        DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
# Help > User's Guide opens <prefix>/<docdir>/guide.md (its figures beside it).
install(FILES "${PROJECT_SOURCE_DIR}/docs/guide.md" "${PROJECT_SOURCE_DIR}/docs/designer.png"
              "${PROJECT_SOURCE_DIR}/docs/designer_error.png"
              "${PROJECT_SOURCE_DIR}/docs/designer_measured.png"
        DESTINATION ${CMAKE_INSTALL_DOCDIR})
