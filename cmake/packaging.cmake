# Installing and packaging: man pages from the executables' own --help (help2man), the
# examples, and a .deb (CPack; `cpack -G DEB` in the build folder) whose dependencies
# come from dpkg-shlibdeps. tests/package/package_test.sh installs that .deb into a
# temporary root and runs it there (ctest package.deb).
set(BUSHING_PACKAGE_NAME bushing-designer)
set(BUSHING_PACKAGE_CONTACT "The Bushing Designer developers <bushing-designer@example.org>")

# ---- man pages: help2man runs each executable's --help and --version ----
# (Not in the sanitizer builds, which build no UI: their instrumented executables are not
# what is installed.)
find_program(HELP2MAN help2man)
find_program(GZIP gzip)
if(HELP2MAN AND GZIP AND BUSHING_BUILD_UI)
  set(_man_dir "${PROJECT_BINARY_DIR}/man")
  set(_man_pages "")
  set(_man_targets bushing-cli bushing-designer)
  set(_man_names "command-line tool of the Bushing Designer"
                 "rubber bushing designer for MSC Adams")
  foreach(_exe _name IN ZIP_LISTS _man_targets _man_names)
    set(_page "${_man_dir}/${_exe}.1.gz")
    add_custom_command(
      OUTPUT "${_page}"
      COMMAND ${CMAKE_COMMAND} -E make_directory "${_man_dir}"
      COMMAND ${CMAKE_COMMAND} -E env QT_QPA_PLATFORM=offscreen
              ${HELP2MAN} --no-info --section=1 "--name=${_name}"
              "--output=${_man_dir}/${_exe}.1" $<TARGET_FILE:${_exe}>
      COMMAND ${GZIP} -9nf "${_man_dir}/${_exe}.1"
      DEPENDS ${_exe}
      COMMENT "Writing the man page of ${_exe} (help2man)" VERBATIM)
    list(APPEND _man_pages "${_page}")
  endforeach()
  add_custom_target(bushing_man_pages ALL DEPENDS ${_man_pages})
  install(FILES ${_man_pages} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
else()
  message(STATUS "no man pages (they need the UI build and help2man, which scripts/setup.sh installs)")
endif()

# ---- the examples and the package's own documents ----
install(DIRECTORY "${PROJECT_SOURCE_DIR}/resources/examples/"
        DESTINATION "${CMAKE_INSTALL_DOCDIR}/examples" PATTERN ".git*" EXCLUDE)
install(FILES "${PROJECT_SOURCE_DIR}/resources/package/copyright"
        DESTINATION "${CMAKE_INSTALL_DOCDIR}")
set(_changelog "${PROJECT_BINARY_DIR}/package/changelog.gz")
add_custom_command(
  OUTPUT "${_changelog}"
  COMMAND ${CMAKE_COMMAND} -E make_directory "${PROJECT_BINARY_DIR}/package"
  COMMAND ${CMAKE_COMMAND} -E copy "${PROJECT_SOURCE_DIR}/resources/package/changelog"
          "${PROJECT_BINARY_DIR}/package/changelog"
  COMMAND ${GZIP} -9nf "${PROJECT_BINARY_DIR}/package/changelog"
  DEPENDS "${PROJECT_SOURCE_DIR}/resources/package/changelog" VERBATIM)
add_custom_target(bushing_changelog ALL DEPENDS "${_changelog}")
install(FILES "${_changelog}" DESTINATION "${CMAKE_INSTALL_DOCDIR}")

# ---- the FMU export's binaries (fmu/): bushing-cli and the designer pack them into each FMU,
# found beside the installed programs (fmu/src/fmu_export.cpp) ----
if(TARGET bushing_fmu_binary)
  install(TARGETS bushing_fmu_binary LIBRARY DESTINATION "${BUSHING_FMU_INSTALL_DIR}/linux64")
  if(BUSHING_BUILD_WIN64)
    install(FILES "${BUSHING_WIN64_DIR}/bushing_fmu.dll"
            DESTINATION "${BUSHING_FMU_INSTALL_DIR}/win64")
  endif()
endif()

# ---- the .deb ----
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME ${BUSHING_PACKAGE_NAME})
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_VENDOR "The Bushing Designer developers")
set(CPACK_PACKAGE_CONTACT ${BUSHING_PACKAGE_CONTACT})
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "rubber bushing models for MSC Adams from calibration points")
# (CPack writes the summary as the synopsis line; this is the extended description.)
set(CPACK_PACKAGE_DESCRIPTION
    "Bushing Designer turns a rubber bushing's calibration points (quasi-\n"
    "static and dynamic stiffness and loss angle) or a supplier's test matrix\n"
    "into the parameters of a nonlinear elastic, Berg friction and Maxwell\n"
    "network model, shows its hysteresis, dynamic stiffness and loss angle,\n"
    "and exports it as Adams FIELD statements for the FIESUB user-subroutine\n"
    "library included here, a test rig and an Adams/Car .bus file. The\n"
    "package holds the Qt designer, bushing-cli and the library.")
string(REPLACE ";" "" CPACK_PACKAGE_DESCRIPTION "${CPACK_PACKAGE_DESCRIPTION}")
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)
include(CPack)
