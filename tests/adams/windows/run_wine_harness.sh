#!/bin/bash
# ctest adams.win64.wine: the win64 FIESUB library (bushing_fiesub.dll) under Wine against
# the Linux library. fiesub_wine_cases (Linux) drives libbushing_fiesub.so and writes the
# calls and its results; fiesub_wine_harness.exe (win64) replays them on the DLL under Wine
# and compares. Exit 77 (ctest: skipped, with the reason printed) where Wine is not
# installed or cannot run a console program here; a deviation fails.
# Usage: run_wine_harness.sh CASES_EXE DLL HARNESS_EXE WORK_DIR TOLERANCE
set -euo pipefail
cases_exe=$1 dll=$2 harness=$3 work=$4 tolerance=$5

wine=""
for w in wine64 /usr/lib/wine/wine64 wine; do
  if command -v "$w" >/dev/null; then wine=$(command -v "$w"); break; fi
done
if [ -z "$wine" ]; then
  echo "SKIPPED: Wine is not installed (Debian package wine64, scripts/setup.sh installs it):" \
       "the win64 FIESUB library is built but not run"
  exit 77
fi

mkdir -p "$work"
# A prefix of the build's own (created on the first run, about 10 s); no display is
# needed for console programs; no Mono or Gecko installers.
export WINEPREFIX="$work/wineprefix" WINEDEBUG=-all WINEDLLOVERRIDES="mscoree,mshtml="
# Unix paths as Windows paths on Wine's Z: drive (the whole file system)
winpath() { local p; p=$(readlink -f "$1"); echo "Z:${p//\//\\}"; }

# Can Wine run a console program here? The harness without arguments prints its usage and
# exits with 2; anything else is Wine failing, not the library.
set +e
probe=$("$wine" "$harness" 2>&1)
status=$?
set -e
if [ "$status" -ne 2 ]; then
  echo "SKIPPED: Wine ($wine) cannot run a console program in this environment (exit" \
       "status $status):"
  echo "$probe" | tail -n 20
  exit 77
fi

"$cases_exe" "$work/cases.txt" "$tolerance"
"$wine" "$harness" "$(winpath "$dll")" "$(winpath "$work/cases.txt")"
