# the shell tests' harness, beside check.h: a work directory removed at the end (with any run
# left in the background), checks that name what they assert, and the closing count
work=$(mktemp -d)
trap 'kill -9 $(jobs -p) 2> /dev/null; rm -rf "$work"' EXIT
pass=0 fail=0
check() { if eval "$1"; then pass=$((pass + 1)); else fail=$((fail + 1)); echo "FAIL: $2"; fi; }
check_summary() {
  echo "$pass passed, $fail failed"
  [ "$fail" -eq 0 ]
}
