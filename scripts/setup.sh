#!/usr/bin/env bash
# One-stop set-up for Bushing Designer on Debian 12.
#   scripts/setup.sh run   install what is missing, build, launch the designer on the
#                          built-in default bushing (or, without a display, print the
#                          CLI's calibration summary of it)
#   scripts/setup.sh test  install what is missing, build, run the whole test suite (ctest)
# Installs Debian packages only (apt-get; sudo is used when not root). Nothing is
# downloaded at build or run time.
#
# `test` runs, in this order (each stage fails the script on any finding):
#   0. the format check: every C++ source under core/, ui/, adams/, fmu/, app/ and tests/ as the
#      root .clang-format writes it (clang-format --dry-run -Werror);
#   1. the sanitizer build: core, CLI, FIESUB library and their tests (no UI) built with
#      AddressSanitizer + UndefinedBehaviorSanitizer in "$build-asan", and its ctest
#      (benchmarks excluded; the FIESUB soak test with 10^6 calls there);
#   1b. the thread stage: the FIESUB library and its thread stress test
#      (tests/adams/fiesub_threads_test.cpp) built with ThreadSanitizer in "$build-tsan", run;
#   2. the fuzz targets (tests/fuzz), built with clang + libFuzzer in "$build-fuzz", each
#      run for BUSHING_FUZZ_SECONDS (default 45) on its seed corpus, two at a time;
#      skipped with a note when clang or libFuzzer is missing;
#   3. the benchmarks, briefly, figures printed;
#   4. the main test suite (ctest), which is the last thing printed: CI reads its summary.
# BUSHING_SANITIZERS=0 skips stages 1, 1b and 2 (for a quick local run).
set -euo pipefail

mode="${1:-run}"
case "$mode" in run|test) ;; *) echo "usage: $0 run|test" >&2; exit 2 ;; esac

here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${BUSHING_BUILD_DIR:-$here/build}"
jobs="$(nproc)"

packages=(
  build-essential cmake ninja-build pkg-config
  qt6-base-dev qt6-svg-dev libqcustomplot-dev
  libeigen3-dev libceres-dev nlohmann-json3-dev libcsv-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libsundials-dev
  libcli11-dev help2man python3 python3-pandas
  dpkg-dev fakeroot file lintian desktop-file-utils
  xvfb xauth
  poppler-utils
  clang libclang-rt-14-dev llvm clang-format
  g++-mingw-w64-x86-64 wine64
  libzip-dev libtinyxml2-dev
  libgsl-dev
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "== installing: ${missing[*]}"
  sudo_cmd=()
  [ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
  "${sudo_cmd[@]}" apt-get update -q
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}"
fi

werror=OFF
[ "${CI:-}" = "true" ] && werror=ON
echo "== configuring ($build)"
cmake -S "$here" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DBUSHING_WARNINGS_AS_ERRORS="$werror" >/dev/null
echo "== building"
cmake --build "$build" -j "$jobs"

# Runs a command with its output in a log file; on failure prints the log's end.
quiet() {
  local log="$1"
  shift
  if ! "$@" >"$log" 2>&1; then
    tail -n 60 "$log"
    echo "== failed: $* (full log: $log)" >&2
    return 1
  fi
}

sanitizer_stage() {
  local asan="${BUSHING_ASAN_BUILD_DIR:-$build-asan}"
  echo "== sanitizer build: ASan + UBSan, no UI ($asan)"
  # -O1 keeps the suite fast enough; asserts and libstdc++'s bounds checks stay on.
  # Warnings are not errors here: GCC 12 reports false -Wmaybe-uninitialized inside
  # <regex> under the sanitizers. The main build enforces the warnings.
  mkdir -p "$asan"
  quiet "$asan/setup-configure.log" cmake -S "$here" -B "$asan" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g" \
    -DCMAKE_CXX_FLAGS="-fsanitize=address,undefined,float-cast-overflow -fno-omit-frame-pointer -fno-sanitize-recover=all -D_GLIBCXX_ASSERTIONS" \
    -DBUSHING_BUILD_UI=OFF -DBUSHING_WARNINGS_AS_ERRORS=OFF
  quiet "$asan/setup-build.log" cmake --build "$asan" -j "$jobs"
  echo "== sanitizer test suite"
  (
    cd "$asan"
    export ASAN_OPTIONS="detect_leaks=1:check_initialization_order=1:strict_init_order=1:detect_stack_use_after_return=1"
    export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
    export BUSHING_SOAK_CALLS=1000000
    ctest -LE bench --output-on-failure -j "$jobs" --timeout 900 >"$asan/ctest.log" 2>&1 || {
      grep -E -A40 "ERROR: (Address|Leak)Sanitizer|runtime error|\*\*\*Failed|Failure" "$asan/ctest.log" | head -n 150
      tail -n 25 "$asan/ctest.log"
      echo "== the sanitizer test suite failed (full log: $asan/ctest.log)" >&2
      exit 1
    }
    grep -E "tests passed|Total Test time" "$asan/ctest.log"
  )
}

thread_stage() {
  local tsan="${BUSHING_TSAN_BUILD_DIR:-$build-tsan}"
  echo "== thread build: ThreadSanitizer, FIESUB library + thread stress test ($tsan)"
  mkdir -p "$tsan"
  quiet "$tsan/setup-configure.log" cmake -S "$here" -B "$tsan" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g" \
    -DCMAKE_CXX_FLAGS="-fsanitize=thread -fno-omit-frame-pointer" \
    -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=thread" -DCMAKE_SHARED_LINKER_FLAGS="-fsanitize=thread" \
    -DBUSHING_BUILD_UI=OFF -DBUSHING_WARNINGS_AS_ERRORS=OFF
  quiet "$tsan/setup-build.log" cmake --build "$tsan" -j "$jobs" --target bushing_fiesub fiesub_thread_tests
  echo "== thread stress test under ThreadSanitizer"
  # halt_on_error: a data race fails the stage, not only the report
  export TSAN_OPTIONS="halt_on_error=1:second_deadlock_stack=1"
  quiet "$tsan/thread-test.log" "$tsan/tests/fiesub_thread_tests" || {
      grep -E -A30 "WARNING: ThreadSanitizer" "$tsan/thread-test.log" | head -n 80
      echo "== the thread stress test failed under ThreadSanitizer (log: $tsan/thread-test.log)" >&2
      exit 1
    }
  grep -E "PASSED|tests ran" "$tsan/thread-test.log"
}

fuzz_stage() {
  local fuzz="${BUSHING_FUZZ_BUILD_DIR:-$build-fuzz}"
  local seconds="${BUSHING_FUZZ_SECONDS:-45}"
  local probe
  probe="$(mktemp -d)"
  if ! command -v clang++ >/dev/null ||
     ! echo 'extern "C" int LLVMFuzzerTestOneInput(const unsigned char*, unsigned long) { return 0; }' |
       clang++ -x c++ -fsanitize=fuzzer,address,undefined - -o "$probe/probe" >/dev/null 2>&1; then
    rm -rf "$probe"
    echo "== fuzzing skipped: clang++ with libFuzzer is not available (packages clang, libclang-rt-14-dev)"
    return 0
  fi
  rm -rf "$probe"
  echo "== fuzz build: clang, libFuzzer + ASan + UBSan ($fuzz)"
  # (warnings are the main GCC build's business; clang's differ and would fail here)
  mkdir -p "$fuzz"
  quiet "$fuzz/setup-configure.log" cmake -S "$here" -B "$fuzz" -G Ninja -DCMAKE_BUILD_TYPE=Release \
    -DCMAKE_CXX_COMPILER=clang++ -DBUSHING_FUZZ=ON -DBUSHING_BUILD_UI=OFF -DBUSHING_WARNINGS_AS_ERRORS=OFF
  quiet "$fuzz/setup-build.log" cmake --build "$fuzz" -j "$jobs" --target fuzz
  echo "== fuzzing, ${seconds} s per target"
  local targets=() t
  for d in "$here"/tests/fuzz/corpus/*/; do targets+=("$(basename "$d")"); done
  mkdir -p "$fuzz/findings"
  export ASAN_OPTIONS="detect_leaks=1"
  export UBSAN_OPTIONS="print_stacktrace=1"
  local running=0
  for t in "${targets[@]}"; do
    mkdir -p "$fuzz/corpus/$t"
    # new inputs go to the build folder's corpus; the seeds in the repository stay as they are
    "$fuzz/tests/hardening/fuzz/fuzz_$t" -max_total_time="$seconds" -timeout=25 -rss_limit_mb=2048 \
      -max_len=8192 -print_final_stats=1 -artifact_prefix="$fuzz/findings/$t-" \
      "$fuzz/corpus/$t" "$here/tests/fuzz/corpus/$t" >"$fuzz/fuzz_$t.log" 2>&1 &
    running=$((running + 1))
    if [ "$running" -ge "$jobs" ]; then
      wait -n || true
      running=$((running - 1))
    fi
  done
  wait || true
  local failed=0 runs
  for t in "${targets[@]}"; do
    runs="$(sed -n 's/^stat::number_of_executed_units: *//p' "$fuzz/fuzz_$t.log")"
    # a crash, sanitizer report, invariant failure, leak, timeout (-timeout) or
    # out-of-memory ends with a SUMMARY line; no statistics means the target did not run
    if grep -qE "^SUMMARY: |ERROR: libFuzzer|invariant violated" "$fuzz/fuzz_$t.log" || [ -z "$runs" ]; then
      failed=1
      echo "== fuzz_$t: FINDING"
      grep -E -B2 -A30 "ERROR:|runtime error|invariant violated" "$fuzz/fuzz_$t.log" | head -n 60
      grep -E "Test unit written" "$fuzz/fuzz_$t.log" || true
      echo "   reproduce: $fuzz/tests/hardening/fuzz/fuzz_$t <file above>; log: $fuzz/fuzz_$t.log"
    else
      echo "   fuzz_$t: $runs executions, no findings"
    fi
  done
  [ "$failed" -eq 0 ] || { echo "== fuzzing found a problem" >&2; exit 1; }
}

format_stage() {
  echo "== format check (clang-format $(clang-format --version | sed 's/.*version //'))"
  local files=()
  while IFS= read -r -d '' f; do files+=("$f"); done < <(
    find "$here/core" "$here/ui" "$here/adams" "$here/fmu" "$here/app" "$here/tests" \
      \( -name '*.cpp' -o -name '*.hpp' -o -name '*.h' \) -print0 | sort -z)
  if ! clang-format --style=file --dry-run -Werror "${files[@]}" 2>"$build/format.log"; then
    head -n 40 "$build/format.log"
    echo "== not formatted: run clang-format -i on the files above (full list: $build/format.log)" >&2
    exit 1
  fi
  echo "   ${#files[@]} files formatted"
}

if [ "$mode" = "test" ]; then
  format_stage
  if [ "${BUSHING_SANITIZERS:-1}" != "0" ]; then
    sanitizer_stage
    thread_stage
    fuzz_stage
  fi
  cd "$build"
  echo "== benchmarks (figures only, never asserted)"
  # one table (tests/bench/bench_report.cpp); the designer benchmark runs offscreen
  ctest -L bench -V 2>&1 | grep -E "^[0-9]+: (Benchmarks:|\||CMake Error|benchmarks failed)" | sed 's/^[0-9]*: //' || true
  echo "== test suite"
  exec ctest -LE bench --output-on-failure -j "$jobs" --timeout 600
fi

designer="$build/app/designer/bushing-designer"
if [ -x "$designer" ] && { [ -n "${DISPLAY:-}" ] || [ -n "${WAYLAND_DISPLAY:-}" ]; }; then
  exec "$designer"
fi
if [ -x "$designer" ]; then
  echo "== no display: the designer needs a desktop session (or run it under xvfb-run)."
fi
echo "== default bushing, calibrated by bushing-cli"
"$build/app/bushing-cli" new > "$build/default_design.json"
exec "$build/app/bushing-cli" calibrate "$build/default_design.json"
