# The FMU export (fmu/): a host of the project's own loads the exported FMU's linux64
# binary and runs it against bushing-cli simulate.
add_executable(fmu_tests fmu_host_test.cpp)
target_link_libraries(fmu_tests PRIVATE bushing_fmu bushing_core PkgConfig::LIBZIP
                                        PkgConfig::TINYXML2 bushing_warnings GTest::gtest_main
                                        ${CMAKE_DL_LIBS})
target_include_directories(fmu_tests PRIVATE ${PROJECT_SOURCE_DIR}/fmu/fmi2)
target_compile_definitions(fmu_tests PRIVATE BUSHING_CLI_PATH="$<TARGET_FILE:bushing-cli>")
add_dependencies(fmu_tests bushing-cli bushing_fmu_binary)
gtest_discover_tests(fmu_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS fmu)
