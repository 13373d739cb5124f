#!/usr/bin/env bash
# docs/README.md's library example: extracted as written, built against the shared library,
# run; it must print what the page says it prints.
set -u
docs=$1 include=$2 lib=$3 cc=$4
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# the first C block of the "Using the library" section, and the block after "it prints"
awk '/^## Using the library/ { on = 1 } on && /^```c$/ { copy = 1; next } copy && /^```$/ { exit } copy' \
    "$docs" > "$work/example.c"
awk '/^it prints$/ { on = 1; next } on && /^```$/ { if (copy) exit; copy = 1; next } copy' \
    "$docs" > "$work/expected"
pass=0 fail=0
check() { if eval "$1"; then pass=$((pass + 1)); else fail=$((fail + 1)); echo "FAIL: $2"; fi; }
check '[ -s "$work/example.c" ] && [ -s "$work/expected" ]' "the page has the example and its output"
"$cc" -std=c11 -D_DEFAULT_SOURCE -Wall -Wextra -Werror -I"$include" "$work/example.c" "$lib" \
    -Wl,-rpath,"$(dirname "$lib")" -lm -o "$work/example" 2> "$work/cc.log"
check '[ $? -eq 0 ]' "the example compiles without a warning"
[ -s "$work/cc.log" ] && cat "$work/cc.log"
"$work/example" > "$work/got" 2>&1
check '[ $? -eq 0 ]' "the example runs"
check 'diff "$work/expected" "$work/got"' "it prints what the page says"
echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ]
