#!/bin/bash
# ctest adams.win64.exports: bushing_fiesub.dll exports the entry points of adams/fiesub.h
# and nothing else (no symbol of the core or of the runtime linked in), and imports from
# Windows system DLLs only (libgcc, libstdc++ and winpthreads are linked in statically).
# Usage: dll_exports_test.sh OBJDUMP DLL
set -euo pipefail
objdump=$1 dll=$2
fail() { echo "FAIL: $*" >&2; exit 1; }
[ -f "$dll" ] || fail "no $dll"
dump=$("$objdump" -p "$dll")

# the export table's names ("[   0] Fiesub" lines after "[Ordinal/Name Pointer] Table")
exported=$(awk '/\[Ordinal\/Name Pointer\] Table/{f=1; next} f && /^\t\[ *[0-9]+\]/{print $NF; next}
  f && !/^\t\[/{f=0}' <<<"$dump" | sort | tr '\n' ' ')
expected="FIESUB Fiesub bushing_fiesub_last_error bushing_fiesub_reset bushing_fiesub_set_host fiesub_ "
[ "$exported" = "$expected" ] || fail "exports '$exported', expected '$expected'"

# the imported DLLs: Windows's own (the C runtime msvcrt.dll or the UCRT's api-ms-win-crt-*
# sets, KERNEL32.dll)
imports=$(awk '/DLL Name:/{print $3}' <<<"$dump" | sort -u | tr '\n' ' ')
for d in $imports; do
  case "${d,,}" in
    kernel32.dll | msvcrt.dll | api-ms-win-crt-*.dll | ucrtbase.dll | advapi32.dll | user32.dll) ;;
    *) fail "imports $d (not a Windows system DLL); all imports: $imports" ;;
  esac
done
echo "exports: $exported"
echo "imports: $imports"
