#!/bin/bash
# ctest fmu.win64.wine: the FMU's win64 binary under Wine against its linux64 binary.
# fmu_wine_cases (Linux) exports the FMUs, runs their linux64 binaries and writes the runs;
# fmu_wine_runner.exe (win64) replays them on binaries/win64/NAME.dll of the same unzipped
# FMU. Exit 77 (skipped, with the reason) where Wine is missing or cannot run a console
# program here.
# Usage: run.sh CASES_EXE RUNNER_EXE WORK_DIR TOLERANCE
set -euo pipefail
cases_exe=$1 runner=$2 work=$3 tolerance=$4

wine=""
for w in wine64 /usr/lib/wine/wine64 wine; do
  if command -v "$w" >/dev/null; then wine=$(command -v "$w"); break; fi
done
if [ -z "$wine" ]; then
  echo "SKIPPED: Wine is not installed (Debian package wine64, scripts/setup.sh installs it)"
  exit 77
fi
mkdir -p "$work"
export WINEPREFIX="$work/wineprefix" WINEDEBUG=-all WINEDLLOVERRIDES="mscoree,mshtml="
winpath() { local p; p=$(readlink -f "$1"); echo "Z:${p//\//\\}"; }
set +e
probe=$("$wine" "$runner" 2>&1)
status=$?
set -e
if [ "$status" -ne 2 ]; then
  echo "SKIPPED: Wine ($wine) cannot run a console program here (exit status $status):"
  echo "$probe" | tail -n 20
  exit 77
fi

"$cases_exe" "$work" "$tolerance"
for name in BushingDefault BushingSix; do
  dir=$(readlink -f "$work/$name")
  # the resource location as a file URI on Wine's Z: drive
  "$wine" "$runner" "$(winpath "$dir/binaries/win64/$name.dll")" "file:///Z:$dir/resources" \
    "$(winpath "$work/$name.cases")"
done
