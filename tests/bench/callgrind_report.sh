#!/usr/bin/env bash
# Instruction counts of the benchmark corpus under callgrind (tests/bench/README.md).
#
#   tests/bench/callgrind_report.sh <build dir> [band rows (default 240: whole frame)]
#
# Builds nothing: it runs <build dir>/tests/bench/fxr_bench_corpus (build it first) under
# `valgrind --tool=callgrind` for 1 and for 11 frames; (Ir(11) - Ir(1)) / 10 is the cost of
# one frame with start-up and corpus generation cancelled out. Printed per frame, per
# triangle and per covered pixel, twice: for the whole frame (clear + draw), and for the
# drawing alone (callgrind collecting only inside fxr_bench::draw_band).
set -euo pipefail

build_dir=${1:?usage: callgrind_report.sh <build dir> [band rows]}
band_rows=${2:-240}
exe="$build_dir/tests/bench/fxr_bench_corpus"
[[ -x $exe ]] || { echo "no $exe: build the fxr_bench_corpus target first" >&2; exit 1; }
command -v valgrind >/dev/null || { echo "valgrind not found (apt-get install valgrind)" >&2; exit 1; }

tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

# Total instructions (Ir) of one callgrind run: ir <frames> [extra valgrind options...]
ir() {
  local frames=$1
  shift
  local out="$tmp/cg.$frames.$#.out"
  valgrind --tool=callgrind --callgrind-out-file="$out" "$@" "$exe" "$frames" "$band_rows" \
    >"$tmp/stdout" 2>"$tmp/valgrind.log" || { cat "$tmp/valgrind.log" >&2; exit 1; }
  awk '/^(summary|totals):/ {print $2; exit}' "$out"
}

# Triangles and covered pixels per frame, as the program reports them.
"$exe" 1 "$band_rows" >"$tmp/counts"
triangles=$(awk '$1 == "triangles_per_frame" {print $2}' "$tmp/counts")
pixels=$(awk '$1 == "covered_px_per_frame" {print $2}' "$tmp/counts")

report() {  # report <label> <Ir for 1 frame> <Ir for 11 frames>
  awk -v label="$1" -v ir1="$2" -v ir11="$3" -v tri="$triangles" -v px="$pixels" 'BEGIN {
    frame = (ir11 - ir1) / 10
    printf "%-22s %12.0f Ir/frame %10.1f Ir/triangle %8.1f Ir/covered px\n", label, frame, frame / tri, frame / px
  }'
}

echo "corpus: $triangles triangles, $pixels covered px per frame, band rows $band_rows"
frame1=$(ir 1)
frame11=$(ir 11)
report "frame (clear + draw)" "$frame1" "$frame11"
draw_only=(--collect-atstart=no "--toggle-collect=fxr_bench::draw_band*")
draw1=$(ir 1 "${draw_only[@]}")
draw11=$(ir 11 "${draw_only[@]}")
report "draw only" "$draw1" "$draw11"
