#!/bin/bash
# bushing-cli export --format fmu (ctest cli.export_fmu): the default design's FMU holds the
# model description, both binaries the build made, the design, and the documentation with
# the datasheet; a bad --units or --out - is refused with exit 2, an invalid design with 1
# and no file. The datasheet is drawn by the UI library: a CLI built without it (WITH_DATASHEET
# 0) writes the FMU without documentation/datasheet.pdf.
# Usage: export_fmu_test.sh BUSHING_CLI PYTHON3 WITH_DATASHEET
set -euo pipefail
cli=$1 py=$2 sheet=$3
fail() { echo "FAIL: $*" >&2; exit 1; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$cli" new >"$work/d.json"
"$cli" export "$work/d.json" --format fmu --out "$work/bushing.fmu" >"$work/out.txt" ||
  fail "export --format fmu failed: $(cat "$work/out.txt")"
grep -q "wrote $work/bushing.fmu (fmu, FMI 2.0 Model Exchange and Co-Simulation, m-N-s)" \
  "$work/out.txt" || fail "unexpected report: $(cat "$work/out.txt")"
"$py" -m zipfile -l "$work/bushing.fmu" >"$work/list.txt"
entries="modelDescription.xml binaries/linux64/bushing.so resources/design.json documentation/index.html"
[ "$sheet" = 1 ] && entries="$entries documentation/datasheet.pdf"
for e in $entries; do
  grep -q "^$e " "$work/list.txt" || fail "the FMU lacks $e: $(cat "$work/list.txt")"
done
"$py" - "$work/bushing.fmu" "$sheet" <<'PY'
import sys, zipfile
z = zipfile.ZipFile(sys.argv[1])
md = z.read("modelDescription.xml").decode()
assert 'fmiVersion="2.0"' in md and "<ModelExchange" in md and "<CoSimulation" in md, md[:400]
linked = b'href="datasheet.pdf"' in z.read("documentation/index.html")
if sys.argv[2] == "1":
    assert z.read("documentation/datasheet.pdf").startswith(b"%PDF-"), "datasheet.pdf is no PDF"
    assert linked, "index.html does not link the datasheet"
else:
    assert "documentation/datasheet.pdf" not in z.namelist() and not linked
PY
set +e
"$cli" export "$work/d.json" --format fmu --out "$work/x.fmu" --units furlongs 2>"$work/err.txt"
[ $? -eq 2 ] && grep -q -- "--units" "$work/err.txt" || fail "a bad --units was not refused"
"$cli" export "$work/d.json" --format fmu --out - 2>"$work/err.txt"
[ $? -eq 2 ] || fail "--out - was not refused"
sed 's/"k_qs": [0-9.]*/"k_qs": -5/' "$work/d.json" >"$work/bad.json"
"$cli" export "$work/bad.json" --format fmu --out "$work/bad.fmu" 2>"$work/err.txt"
rc=$?
set -e
[ $rc -ne 0 ] || fail "an invalid design was exported"
[ ! -e "$work/bad.fmu" ] || fail "an invalid design left a file"
echo ok
