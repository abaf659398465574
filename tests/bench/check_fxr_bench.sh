#!/usr/bin/env bash
# CTest bench.fxr_bench_counts: `fxr bench` renders torus-2304 and prints the counts the
# benchmark needs, with plausible values; band rendering gives the whole frame's bytes.
set -euo pipefail
fxr=${1:?usage: check_fxr_bench.sh <fxr>}
whole=$("$fxr" bench torus-2304 --frames 2 --hash)
banded=$("$fxr" bench torus-2304 --frames 2 --hash --band-height 7)
compact=$("$fxr" bench torus-2304 --frames 2 --hash --compact)
key() { awk -v k="$1" '$1 == k {print $2}' <<<"$2"; }
fail() { echo "check_fxr_bench: $*" >&2; echo "$whole" >&2; exit 1; }
[[ $(key frames "$whole") == 2 ]] || fail "frames is not 2"
[[ $(key triangles_submitted_per_frame "$whole") == 2304 ]] || fail "torus-2304 submits 2304 triangles"
awk -v d="$(key triangles_drawn_per_frame "$whole")" -v c="$(key triangles_culled_per_frame "$whole")" \
  'BEGIN {exit !(d > 500 && d < 1500 && c > 900 && c < 1500)}' || fail "drawn/culled out of range"
awk -v p="$(key covered_px_per_frame "$whole")" 'BEGIN {exit !(p > 10000 && p < 40000)}' ||
  fail "covered pixels out of range"
[[ $(key memory_working_bytes "$whole") -gt 300000 ]] || fail "whole-frame working memory too small"
[[ $(key memory_working_bytes "$banded") -lt $(key memory_working_bytes "$whole") ]] ||
  fail "bands of 7 rows need less memory than the whole frame"
[[ $(key hash "$whole") == "$(key hash "$banded")" ]] ||
  fail "banded hash $(key hash "$banded") differs from whole-frame hash $(key hash "$whole")"
[[ $(key hash "$compact") == "$(key hash "$whole")" ]] ||
  fail "--compact hash $(key hash "$compact") differs from whole-frame hash $(key hash "$whole")"
[[ $(key renderer "$compact") == compact && $(key band_rows "$compact") == 8 ]] ||
  fail "--compact renders in bands of 8 rows"
[[ $(key memory_working_bytes "$compact") -le 16384 ]] ||
  fail "--compact working memory $(key memory_working_bytes "$compact") B > 16384 B"
"$fxr" bench no-such-scene --frames 1 >/dev/null 2>&1 && fail "an unknown scene must fail"
echo "check_fxr_bench: ok ($(key covered_px_per_frame "$whole") px/frame, hash $(key hash "$whole"))"
