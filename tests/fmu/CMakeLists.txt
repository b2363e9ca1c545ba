# The FMU export (fmu/): a host of the project's own loads the exported FMU's linux64
# binary and runs it against bushing-cli simulate.
add_executable(fmu_tests fmu_host_test.cpp)
target_link_libraries(fmu_tests PRIVATE bushing_fmu bushing_core PkgConfig::LIBZIP
                                        PkgConfig::TINYXML2 bushing_warnings GTest::gtest_main
                                        ${CMAKE_DL_LIBS})
target_include_directories(fmu_tests PRIVATE ${PROJECT_SOURCE_DIR}/fmu/fmi2)
target_compile_definitions(fmu_tests PRIVATE BUSHING_CLI_PATH="$<TARGET_FILE:bushing-cli>")
add_dependencies(fmu_tests bushing-cli bushing_fmu_binary)
# Model Exchange under SUNDIALS CVODE (libsundials-dev); without it those cases are not built
find_path(SUNDIALS_CVODE_INCLUDE_DIR cvode/cvode.h)
find_library(SUNDIALS_CVODE_LIBRARY sundials_cvode)
find_library(SUNDIALS_NVECSERIAL_LIBRARY sundials_nvecserial)
if(SUNDIALS_CVODE_INCLUDE_DIR AND SUNDIALS_CVODE_LIBRARY AND SUNDIALS_NVECSERIAL_LIBRARY)
  target_compile_definitions(fmu_tests PRIVATE BUSHING_HAVE_CVODE)
  target_include_directories(fmu_tests PRIVATE ${SUNDIALS_CVODE_INCLUDE_DIR})
  target_link_libraries(fmu_tests PRIVATE ${SUNDIALS_CVODE_LIBRARY} ${SUNDIALS_NVECSERIAL_LIBRARY})
else()
  message(STATUS "SUNDIALS CVODE not found (libsundials-dev): the FMU's Model Exchange test is "
                 "not built")
endif()
gtest_discover_tests(fmu_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS fmu)

# The FMU's win64 binary under Wine against its linux64 binary (skipped, with the reason,
# where Wine cannot run).
if(BUSHING_BUILD_WIN64)
  find_program(BASH_PROGRAM bash)
  add_executable(fmu_wine_cases fmu_wine_cases.cpp)
  target_link_libraries(fmu_wine_cases PRIVATE bushing_fmu bushing_core PkgConfig::LIBZIP
                                               PkgConfig::TINYXML2 bushing_warnings ${CMAKE_DL_LIBS})
  target_include_directories(fmu_wine_cases PRIVATE ${PROJECT_SOURCE_DIR}/fmu/fmi2)
  add_dependencies(fmu_wine_cases bushing_fmu_binary bushing_fiesub_win64)
  add_test(NAME fmu.win64.wine
           COMMAND ${BASH_PROGRAM} ${CMAKE_CURRENT_SOURCE_DIR}/windows/run.sh
                   $<TARGET_FILE:fmu_wine_cases> ${BUSHING_WIN64_DIR}/fmu_wine_runner.exe
                   ${CMAKE_CURRENT_BINARY_DIR}/wine 1e-9)
  find_program(MINGW_OBJDUMP x86_64-w64-mingw32-objdump)
  if(MINGW_OBJDUMP)
    add_test(NAME fmu.win64.exports
             COMMAND ${BASH_PROGRAM} ${CMAKE_CURRENT_SOURCE_DIR}/windows/dll_exports.sh
                     ${MINGW_OBJDUMP} ${BUSHING_WIN64_DIR}/bushing_fmu.dll)
    set_tests_properties(fmu.win64.exports PROPERTIES LABELS "fmu;win64")
  endif()
  set_tests_properties(fmu.win64.wine PROPERTIES LABELS "fmu;win64" SKIP_RETURN_CODE 77
                                                 TIMEOUT 300)
endif()
