#!/bin/bash
# The .deb as a user gets it (ctest package.deb): cpack builds it from this build folder,
# dpkg-deb unpacks it into a temporary root (no system change, no root needed), and the
# programs run from there: `bushing-cli new` and `check`, `bushing-designer --version`
# offscreen. The package lists its desktop entry, icon, man pages, library and guide, its
# dependencies come from dpkg-shlibdeps, and lintian reports no errors on it.
# Usage: package_test.sh BUILD_DIR VERSION
set -euo pipefail
build=$1 version=$2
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
