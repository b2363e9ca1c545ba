# The README's Adams library recipe, run as written (g++ standing in for the Adams SDK's
# link step): it compiles the sources the README names and checks what the library exports.
find_program(BASH_PROGRAM bash)
find_program(NM_PROGRAM nm)
if(BASH_PROGRAM AND NM_PROGRAM AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  add_test(NAME AdamsLibraryRecipe
           COMMAND ${BASH_PROGRAM} ${CMAKE_CURRENT_SOURCE_DIR}/library_recipe_test.sh
                   ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR} ${PROJECT_VERSION})
  set_tests_properties(AdamsLibraryRecipe PROPERTIES LABELS "adams;recipe" TIMEOUT 1200)
endif()

# The win64 FIESUB library (adams/windows): its exports and imports, and the Wine harness
# against the Linux library (skipped, with the reason, where Wine cannot run).
if(BUSHING_BUILD_WIN64 AND BASH_PROGRAM)
  find_program(MINGW_OBJDUMP x86_64-w64-mingw32-objdump)
  if(MINGW_OBJDUMP)
    add_test(NAME adams.win64.exports
             COMMAND ${BASH_PROGRAM} ${CMAKE_CURRENT_SOURCE_DIR}/windows/dll_exports_test.sh
                     ${MINGW_OBJDUMP} ${BUSHING_WIN64_DIR}/bushing_fiesub.dll)
    set_tests_properties(adams.win64.exports PROPERTIES LABELS "adams;win64")
  endif()
  add_executable(fiesub_wine_cases fiesub_wine_cases.cpp)
  target_link_libraries(fiesub_wine_cases PRIVATE bushing_core bushing_warnings ${CMAKE_DL_LIBS})
  target_include_directories(fiesub_wine_cases PRIVATE ${PROJECT_SOURCE_DIR}/adams)
  target_compile_definitions(fiesub_wine_cases PRIVATE
    BUSHING_FIESUB_PATH="$<TARGET_FILE:bushing_fiesub>")
  add_dependencies(fiesub_wine_cases bushing_fiesub bushing_fiesub_win64)
  # 1e-9 of peak: the two builds differ in their C runtime's exp and pow (glibc, MinGW-w64)
  add_test(NAME adams.win64.wine
           COMMAND ${BASH_PROGRAM} ${CMAKE_CURRENT_SOURCE_DIR}/windows/run_wine_harness.sh
                   $<TARGET_FILE:fiesub_wine_cases> ${BUSHING_WIN64_DIR}/bushing_fiesub.dll
                   ${BUSHING_WIN64_DIR}/fiesub_wine_harness.exe
                   ${CMAKE_CURRENT_BINARY_DIR}/wine 1e-9)
  set_tests_properties(adams.win64.wine PROPERTIES LABELS "adams;win64" SKIP_RETURN_CODE 77
                                                   TIMEOUT 300)
endif()
