#!/bin/bash
# ctest fmu.win64.exports: the FMU's bushing_fmu.dll exports the FMI 2.0 functions
# (fmi2*) and nothing else, and imports from Windows system DLLs only.
# Usage: dll_exports.sh OBJDUMP DLL
set -euo pipefail
objdump=$1 dll=$2
fail() { echo "FAIL: $*" >&2; exit 1; }
dump=$("$objdump" -p "$dll")
exported=$(awk '/\[Ordinal\/Name Pointer\] Table/{f=1; next} f && /^\t\[ *[0-9]+\]/{print $NF; next}
  f && !/^\t\[/{f=0}' <<<"$dump" | sort)
others=$(grep -v '^fmi2' <<<"$exported" || true)
[ -z "$others" ] || fail "exports beyond fmi2*: $others"
for f in fmi2Instantiate fmi2DoStep fmi2GetReal fmi2FreeInstance fmi2GetVersion; do
  grep -qx "$f" <<<"$exported" || fail "does not export $f"
done
imports=$(awk '/DLL Name:/{print $3}' <<<"$dump" | sort -u | tr '\n' ' ')
for d in $imports; do
  case "${d,,}" in
    kernel32.dll | msvcrt.dll | api-ms-win-crt-*.dll | ucrtbase.dll) ;;
    *) fail "imports $d (not a Windows system DLL)" ;;
  esac
done
echo "exports $(wc -l <<<"$exported") fmi2 functions; imports: $imports"
