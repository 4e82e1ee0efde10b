#!/usr/bin/env bash
# expect_bad_input.sh NEEDLE CMD [ARGS...]: passes when CMD exits 2 (bad input) and its output
# names NEEDLE (the file, key or flag at fault).
needle="$1"; shift
output="$("$@" 2>&1)"
rc=$?
printf '%s\n' "$output"
[ "$rc" -eq 2 ] || { echo "expected exit 2, got $rc" >&2; exit 1; }
grep -qF -- "$needle" <<<"$output" || { echo "output does not name '$needle'" >&2; exit 1; }
