# libFuzzer targets for every reader of outside data: the design file, the .adm fragment,
# the displacement-history CSV, the measured-data importer and the FIESUB par-list.
#
#   BUSHING_FUZZ=OFF (default): each target is built as a plain "replay" executable that
#     runs its seed corpus (corpus/<target>/); ctest runs them (label hardening), so the
#     normal and the sanitizer builds check every seed and every saved finding.
#   BUSHING_FUZZ=ON (clang only): fuzz_<target> executables with libFuzzer, ASan and
#     UBSan, and bushing_core instrumented the same way. Build them in a build folder of
#     their own, e.g.
#       cmake -S . -B build-fuzz -G Ninja -DCMAKE_CXX_COMPILER=clang++ -DBUSHING_FUZZ=ON -DBUSHING_BUILD_UI=OFF
#       cmake --build build-fuzz --target fuzz
#       build-fuzz/tests/hardening/fuzz/fuzz_design -max_total_time=60 tests/fuzz/corpus/design
option(BUSHING_FUZZ "Build libFuzzer targets (clang; instruments bushing_core with ASan and UBSan)" OFF)

set(BUSHING_FUZZ_TARGETS design adm csv parlist measured)

if(BUSHING_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "BUSHING_FUZZ needs clang (libFuzzer); configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  set(_sanitizers -fsanitize=address,undefined,float-cast-overflow -fno-sanitize-recover=all
                  -fno-omit-frame-pointer -g)
  # The code under test is the core: coverage-instrument it and put it under the
  # sanitizers. Its consumers link the sanitizer runtimes through the interface.
  foreach(_layer IN LISTS BUSHING_CORE_LAYER_TARGETS)
    target_compile_options(${_layer} PRIVATE -fsanitize=fuzzer-no-link ${_sanitizers})
    target_compile_definitions(${_layer} PUBLIC _GLIBCXX_ASSERTIONS)
  endforeach()
  target_compile_options(bushing_field PRIVATE -fsanitize=fuzzer-no-link ${_sanitizers})
  # Comparison tracing guides the fuzzer through the readers; in the dense linear algebra
  # of the viscous realisation (run for every accepted par-list) it only costs: without
  # this, fuzz_parlist ran three times slower.
  foreach(_numeric model/nnls.cpp model/viscous.cpp)
    if(EXISTS "${PROJECT_SOURCE_DIR}/core/src/${_numeric}")
      set_source_files_properties("${PROJECT_SOURCE_DIR}/core/src/${_numeric}" DIRECTORY "${PROJECT_SOURCE_DIR}/core"
                                  PROPERTIES COMPILE_OPTIONS -fno-sanitize-coverage=trace-cmp)
    endif()
  endforeach()
  target_link_options(bushing_core INTERFACE -fsanitize=address,undefined)
  add_custom_target(fuzz)
  foreach(t IN LISTS BUSHING_FUZZ_TARGETS)
    add_executable(fuzz_${t} fuzz_${t}.cpp fuzz_support.hpp)
    target_link_libraries(fuzz_${t} PRIVATE bushing_core bushing_field bushing_warnings)
    target_compile_options(fuzz_${t} PRIVATE -fsanitize=fuzzer ${_sanitizers})
    target_link_options(fuzz_${t} PRIVATE -fsanitize=fuzzer ${_sanitizers})
    add_dependencies(fuzz fuzz_${t})
  endforeach()
else()
  foreach(t IN LISTS BUSHING_FUZZ_TARGETS)
    add_executable(fuzz_${t}_replay fuzz_${t}.cpp replay_main.cpp fuzz_support.hpp)
    target_link_libraries(fuzz_${t}_replay PRIVATE bushing_core bushing_field bushing_warnings)
    add_test(NAME fuzz_replay.${t} COMMAND fuzz_${t}_replay ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${t})
    set_tests_properties(fuzz_replay.${t} PROPERTIES LABELS "hardening;fuzz-replay" TIMEOUT 300)
  endforeach()
endif()
