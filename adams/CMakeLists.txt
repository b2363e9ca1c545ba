# The Adams side of the project, built from the core.
# bushing_field: FieldInstance, one FIELD's evaluator and its accepted-state scheme. A
# static library of its own so that the tests and the fuzz target drive the same code as
# the solver library without dlopen.
add_library(bushing_field STATIC field_instance.cpp field_instance.hpp)
target_include_directories(bushing_field PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(bushing_field PUBLIC bushing_core PRIVATE bushing_warnings)
set_target_properties(bushing_field PROPERTIES POSITION_INDEPENDENT_CODE ON)

# libbushing_fiesub.so: the Adams FIELD user subroutine.
add_library(bushing_fiesub SHARED fiesub.cpp fiesub.h array_parlist.cpp array_parlist.hpp)
target_include_directories(bushing_fiesub PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(bushing_fiesub PRIVATE bushing_field bushing_warnings)
# Export the FIESUB entries only; the core linked in stays private to the library.
target_link_options(bushing_fiesub PRIVATE "LINKER:--exclude-libs,ALL")
set_target_properties(bushing_fiesub PROPERTIES
  C_VISIBILITY_PRESET hidden CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
target_compile_definitions(bushing_fiesub PRIVATE BUSHING_FIESUB_BUILD)  # dllexport on Windows
# ROUTINE = bushing_fiesub::Fiesub (the exporter's default) names the library without the
# lib prefix; the Adams documentation found does not say whether Adams adds one on Linux,
# so the build provides both names: bushing_fiesub.so (what the README's Adams recipe
# writes) as a link to libbushing_fiesub.so (docs/guide.md section 5).
if(NOT WIN32)
  add_custom_command(TARGET bushing_fiesub POST_BUILD
    COMMAND ${CMAKE_COMMAND} -E create_symlink $<TARGET_FILE_NAME:bushing_fiesub>
            ${CMAKE_CURRENT_BINARY_DIR}/bushing_fiesub${CMAKE_SHARED_LIBRARY_SUFFIX}
    VERBATIM)
endif()
# A plug-in that Adams loads by its path, not a system library: its own folder, so that
# the dynamic linker's search path and ldconfig are not involved.
install(TARGETS bushing_fiesub LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/bushing-designer)
install(FILES fiesub.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/bushing)
