#!/bin/bash
# Runs the README's Adams library recipe (the block between the adams-library-recipe
# markers) as written, with a stand-in for the Adams SDK's `mdi -c cr-u` link step
# (g++ -shared, refusing undefined symbols), and checks what the library exports.
# Usage: library_recipe_test.sh SOURCE_DIR BUILD_DIR PROJECT_VERSION
set -euo pipefail
src=$1 build=$2 version=$3
fail() { echo "FAIL: $*" >&2; exit 1; }

block=$(awk '/<!-- adams-library-recipe/{f=1; next} /<!-- end adams-library-recipe -->/{f=0} f' \
  "$src/README.md" | sed '/^```/d')
[ -n "$block" ] || fail "no adams-library-recipe block in README.md"
grep -qF "BUSHING_VERSION='\"$version\"'" <<<"$block" ||
  fail "the recipe's BUSHING_VERSION is not the project's version $version"
grep -q '^mdi -c cr-u ' <<<"$block" || fail "the recipe has no 'mdi -c cr-u' line"
# the recipe's sources are the library's list (adams/fiesub_sources.cmake), in any order
listed=$(awk '/^set\(BUSHING_FIESUB_SOURCES/{f=1; next} f && /^\)/{f=0} f {print $1}' \
  "$src/adams/fiesub_sources.cmake" | sort | tr '\n' ' ')
recipe=$(sed -n '/^SRC="/,/"$/p' <<<"$block" | tr -d '"' | sed 's/^SRC=//' | tr ' ' '\n' |
  sed '/^$/d' | sort | tr '\n' ' ')
[ -n "$listed" ] || fail "no BUSHING_FIESUB_SOURCES in adams/fiesub_sources.cmake"
[ "$recipe" = "$listed" ] ||
  fail "the recipe compiles '$recipe', adams/fiesub_sources.cmake lists '$listed'"
# ... and so does the README's MSVC recipe for Windows (for %f in (...) do cl ...)
windows=$(awk '/for %f in \(/{f=1} f {print} f && /\) do/{exit}' "$src/README.md" |
  sed 's/for %f in (//; s/) do.*//; s/\^//g' | tr ' ' '\n' | sed '/^$/d' | tr '\\' '/' | sort |
  tr '\n' ' ')
[ "$windows" = "$listed" ] ||
  fail "the README's Windows recipe compiles '$windows', adams/fiesub_sources.cmake lists '$listed'"

out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
# mdi -c cr-u n FILES... -n LIBRARY ex: link FILES into LIBRARY
mdi() {
  [ "$1 $2 $3" = "-c cr-u n" ] || { echo "mdi stand-in: unexpected '$1 $2 $3'" >&2; return 1; }
  shift 3
  local files=()
  while [ "$#" -gt 0 ] && [ "$1" != "-n" ]; do files+=("$1"); shift; done
  [ "$#" -eq 3 ] && [ "$3" = "ex" ] || { echo "mdi stand-in: expected -n LIBRARY ex" >&2; return 1; }
  g++ -shared -Wl,--no-undefined -o "$2" "${files[@]}"
}
cxx=g++
command -v ccache >/dev/null && cxx="ccache g++"
cd "$src"
BUILD=$build OUT=$out CXX=$cxx bash -c "$(declare -f mdi); set -e; $block" ||
  fail "the recipe did not build"
lib=$out/bushing_fiesub.so
[ -f "$lib" ] || fail "the recipe wrote no $lib"

# the entry points of adams/fiesub.h are exported, no symbol of the core
exported=$(nm -D --defined-only "$lib" | awk '$2 == "T" {print $3}' | sort | tr '\n' ' ')
expected="FIESUB Fiesub bushing_fiesub_last_error bushing_fiesub_reset bushing_fiesub_set_host fiesub_ "
[ "$exported" = "$expected" ] || fail "exports '$exported', expected '$expected'"
# the Adams utilities stay weak references the solver resolves
# (grep reads all of nm's output: with pipefail, grep -q leaving early makes nm's SIGPIPE
# fail the pipeline once the symbol table outgrows the pipe's buffer)
nm -D "$lib" | grep ' w c_errmes$' >/dev/null || fail "c_errmes is not a weak reference"
# the library loads and needs only the C++ runtime
if ldd "$lib" | grep -E 'libcsv|libnlopt|libceres|libnlohmann' >/dev/null; then
  fail "depends on a third-party library"
fi

# the CMake build provides the library under the ROUTINE default's name too
for name in bushing_fiesub.so libbushing_fiesub.so; do
  nm -D --defined-only "$build/adams/$name" | grep ' T Fiesub$' >/dev/null ||
    fail "$build/adams/$name does not export Fiesub"
done
echo "recipe built $(echo $exported | wc -w) exported entry points"
