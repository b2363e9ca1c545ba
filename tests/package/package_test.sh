#!/bin/bash
# The .deb as a user gets it (ctest package.deb): cpack builds it from this build folder,
# dpkg-deb unpacks it into a temporary root (no system change, no root needed), and the
# programs run from there: `bushing-cli new` and `check`, `bushing-designer --version`
# offscreen. The package lists its desktop entry, icon, man pages, library and guide, its
# dependencies come from dpkg-shlibdeps, and lintian reports no errors on it. Where the build
# has the FMU export (FMU=1), the package holds its binaries (linux64, and win64 where
# WIN64=1), and the unpacked bushing-cli, run from another folder, packs the package's own.
# Usage: package_test.sh BUILD_DIR VERSION [FMU [WIN64]]
set -euo pipefail
build=$1 version=$2 fmu=${3:-0} win64=${4:-0}
fail() { echo "FAIL: $*" >&2; exit 1; }
for tool in cpack dpkg-deb; do command -v "$tool" >/dev/null || fail "$tool not found"; done

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
(cd "$build" && cpack -G DEB -B "$work/out" >"$work/cpack.log" 2>&1) ||
  { cat "$work/cpack.log" >&2; fail "cpack -G DEB failed"; }
deb=$(ls "$work"/out/*.deb 2>/dev/null | head -1)
[ -n "$deb" ] || fail "cpack wrote no .deb"
echo "package: $(basename "$deb")"

# what it holds
dpkg-deb -c "$deb" | awk '{print $6}' | sed 's|^\./|/|' >"$work/files"
for f in /usr/bin/bushing-cli /usr/bin/bushing-designer \
         /usr/share/applications/bushing-designer.desktop \
         /usr/share/icons/hicolor/scalable/apps/bushing-designer.svg \
         /usr/share/man/man1/bushing-cli.1.gz /usr/share/man/man1/bushing-designer.1.gz \
         /usr/include/bushing/fiesub.h /usr/share/doc/bushing-designer/guide.md \
         /usr/share/doc/bushing-designer/copyright /usr/share/doc/bushing-designer/changelog.gz \
         /usr/share/doc/bushing-designer/examples/synthetic_loops.csv; do
  grep -qxF "$f" "$work/files" || fail "the package lacks $f"
done
grep -qE '^/usr/lib/([^/]+/)?bushing-designer/libbushing_fiesub\.so' "$work/files" ||
  fail "the package lacks the FIESUB library"

# the FMU export's binaries (cmake/packaging.cmake), found beside the installed programs
fmudir='^/usr/lib/([^/]+/)?bushing-designer/fmu'
if [ "$fmu" = 1 ]; then
  grep -qE "$fmudir/linux64/bushing_fmu\.so\$" "$work/files" ||
    fail "the package lacks the FMU's linux64 binary (lib/.../bushing-designer/fmu/linux64)"
  if [ "$win64" = 1 ]; then
    grep -qE "$fmudir/win64/bushing_fmu\.dll\$" "$work/files" ||
      fail "the package lacks the FMU's win64 binary (lib/.../bushing-designer/fmu/win64)"
  fi
fi

# its control fields: the version, and dependencies found by dpkg-shlibdeps (Qt, libstdc++)
[ "$(dpkg-deb -f "$deb" Version)" = "$version" ] || fail "Version is not $version"
depends=$(dpkg-deb -f "$deb" Depends)
echo "Depends: $depends"
for lib in libc6 libstdc++6 libqt6widgets6; do
  grep -q "$lib" <<<"$depends" || fail "Depends lacks $lib (shlibdeps): $depends"
done

# run from the unpacked root
root=$work/root
dpkg-deb -x "$deb" "$root"
cli=$root/usr/bin/bushing-cli
"$cli" new >"$work/b.json" || fail "bushing-cli new failed"
"$cli" check "$work/b.json" >"$work/check.txt" || { cat "$work/check.txt" >&2; fail "bushing-cli check failed"; }
grep -q "^ok: the design passes every check" "$work/check.txt" || { cat "$work/check.txt" >&2; fail "check said nothing valid"; }
if [ "$fmu" = 1 ]; then
  # from another folder: the FMU's binaries are the unpacked package's, not the build tree's
  mkdir "$work/elsewhere"
  (cd "$work/elsewhere" && "$cli" export "$work/b.json" --format fmu --out b.fmu) \
    >"$work/fmu.txt" 2>&1 ||
    { cat "$work/fmu.txt" >&2; fail "bushing-cli export --format fmu failed"; }
  cat "$work/fmu.txt"
  so=$(find "$root/usr/lib" -path '*/bushing-designer/fmu/linux64/bushing_fmu.so' | head -1)
  [ -n "$so" ] || fail "the unpacked package has no fmu/linux64/bushing_fmu.so"
  grep -qF "binaries: linux64 from $so" "$work/fmu.txt" ||
    fail "the FMU's linux64 binary is not the package's ($so)"
  if [ "$win64" = 1 ]; then
    grep -qE "win64 from $root/usr/lib/([^/]+/)?bushing-designer/fmu/win64/bushing_fmu\.dll\$" \
      "$work/fmu.txt" ||
      fail "the FMU's win64 binary is not the package's"
  fi
  grep -qF "$build" "$work/fmu.txt" && fail "the FMU took a file from the build tree"
  # the zip holds that file as binaries/linux64/b.so
  python3 - "$work/elsewhere/b.fmu" "$so" <<'PY' || fail "the FMU's binaries/linux64/b.so is not the package's binary"
import sys, zipfile
z = zipfile.ZipFile(sys.argv[1])
names = set(z.namelist())
for n in ("modelDescription.xml", "binaries/linux64/b.so", "resources/design.json"):
    if n not in names:
        sys.exit("no " + n)
if z.read("binaries/linux64/b.so") != open(sys.argv[2], "rb").read():
    sys.exit("binaries/linux64/b.so differs from " + sys.argv[2])
PY
fi
v=$(QT_QPA_PLATFORM=offscreen "$root/usr/bin/bushing-designer" --version)
grep -qF "$version" <<<"$v" || fail "bushing-designer --version said '$v'"
zcat "$root/usr/share/man/man1/bushing-cli.1.gz" | grep -q '^\.SH' || fail "the CLI man page has no sections"
command -v desktop-file-validate >/dev/null &&
  { desktop-file-validate "$root/usr/share/applications/bushing-designer.desktop" ||
      fail "desktop-file-validate refused the desktop entry"; }

# lintian: no errors (warnings are printed, not failed)
if command -v lintian >/dev/null; then
  lintian --tag-display-limit 0 "$deb" >"$work/lintian.txt" 2>&1 || true
  cat "$work/lintian.txt"
  ! grep -q '^E: ' "$work/lintian.txt" || fail "lintian reports errors"
else
  echo "lintian not installed: not run (scripts/setup.sh installs it)"
fi
echo "ok"
