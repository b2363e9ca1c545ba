#!/bin/sh
# The man page help2man makes of bushing-cli --help and --version (as the install's is made):
# it runs, and the page has the synopsis, every command, the options and the exit status.
# usage: help2man_test.sh BUSHING_CLI OUT_DIR
set -eu
cli=$1
out=$2/bushing-cli.1
mkdir -p "$2"
if ! command -v help2man >/dev/null 2>&1; then
    echo "help2man is not installed: skipped"
    exit 77
fi
help2man --no-info --name "rubber-bushing models for MSC Adams" --output "$out" "$cli"
for want in '^\.SH SYNOPSIS' '^\.SH DESCRIPTION' '^\.SH OPTIONS' 'Exit status' 'bushing\\-cli 0\|bushing-cli [0-9]' \
    'datasheet DESIGN' 'export DESIGN' 'compare\\-routines\|compare-routines' '\\-\\-version\|--version'; do
    if ! grep -q "$want" "$out"; then
        echo "the man page lacks $want:" >&2
        cat "$out" >&2
        exit 1
    fi
done
echo "help2man wrote $out"
