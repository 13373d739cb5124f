#!/usr/bin/env bash
# Regression test: every malformed case must be rejected with exit status 2, an error naming
# "<file>:<line>: <field>" (from the case's `expect` file), no output directory and no change
# to the case directory.
#   usage: bash run_malformed.sh BEAMRIDER_BINARY CORPUS_DIR
set -u

if [ $# -ne 2 ]; then
    echo "usage: $0 BEAMRIDER_BINARY CORPUS_DIR" >&2
    exit 2
fi
bin=$(cd "$(dirname "$1")" 2>/dev/null && pwd)/$(basename "$1")
corpus=$(cd "$2" && pwd) || exit 2
[ -x "$bin" ] || { echo "not executable: $bin" >&2; exit 2; }

work=$(mktemp -d "${TMPDIR:-/tmp}/malformed.XXXXXX") || exit 2
trap 'rm -rf "$work"' EXIT
trap 'exit 130' INT TERM

# listing with checksums of every file below a directory
snapshot() { (cd "$1" && find . | LC_ALL=C sort && find . -type f -exec sha256sum {} + | LC_ALL=C sort); }

check() {  # check NAME: prints nothing if the case passes, else the reason
    local name=$1 case="$work/$1/case" out="$work/$1/out" loc field before rc
    mkdir -p "$work/$name" && cp -R "$corpus/$name" "$case" && rm -f "$case/expect" ||
        { echo "cannot copy the case"; return; }
    { read -r loc && read -r field; } 2>/dev/null <"$corpus/$name/expect" || { echo "bad expect file"; return; }
    before=$(snapshot "$case")

    "$bin" simulate "$case" --out "$out" --quiet --no-plot >"$work/$name/stdout" 2>"$work/$name/stderr"
    rc=$?
    local err; err=$(head -c 2000 "$work/$name/stderr")
    [ "$rc" -eq 2 ] || { echo "simulate exit status $rc, stderr: $err"; return; }
    grep -qF -- "/$loc: $field" "$work/$name/stderr" ||
        { echo "stderr lacks '$loc: $field': $err"; return; }
    [ ! -e "$out" ] || { echo "simulate created the output directory"; return; }
    [ "$(snapshot "$case")" = "$before" ] || { echo "simulate changed the case directory"; return; }

    "$bin" info "$case" >/dev/null 2>"$work/$name/stderr.info"
    rc=$?
    [ "$rc" -eq 2 ] || { echo "info exit status $rc, stderr: $(head -c 2000 "$work/$name/stderr.info")"; return; }
    [ "$(snapshot "$case")" = "$before" ] || { echo "info changed the case directory"; return; }
}

passed=0 failed=0
for dir in "$corpus"/*/; do
    name=$(basename "$dir")
    reason=$(check "$name")
    if [ -z "$reason" ]; then
        echo "ok $name"; passed=$((passed + 1))
    else
        echo "FAIL $name: $reason"; failed=$((failed + 1))
    fi
done
echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
