#!/bin/sh
# run_unprivileged.sh BINARY ARGS...: runs BINARY as `nobody` when called as root (so
# permission checks mean something), else as the caller. The binary is copied to a
# temporary folder nobody can reach.
set -eu
bin="$1"
shift
if [ "$(id -u)" != 0 ]; then exec "$bin" "$@"; fi
if ! command -v setpriv >/dev/null 2>&1; then
  echo "setpriv not found: cannot drop root for the permission cases" >&2
  exit 1
fi
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
cp "$bin" "$tmp/"
chmod 755 "$tmp" "$tmp/$(basename "$bin")"
cd "$tmp"
setpriv --reuid=65534 --regid=65534 --clear-groups "$tmp/$(basename "$bin")" "$@"
