#!/usr/bin/env bash
# Instructions per frame of `fxr bench` under callgrind for torus-2304 and demo, and of the
# same torus through Mesa (OSMesa: llvmpipe single-threaded and softpipe) when the optional
# fxr_osmesa_torus was built (libosmesa6-dev), so the ratio comes out of one run.
#
#   tests/bench/fxr_bench_report.sh <build dir> [frames (default 100)]
#
# Builds nothing (build the fxr and, optionally, fxr_osmesa_torus targets first). Each
# figure is (Ir(N frames) - Ir(1 frame)) / (N - 1) of the whole program: start-up, scene
# loading and mesh generation cancel out; what is left is one frame: clear, vertex stage,
# lighting, clipping, setup, scan conversion and RGB565 output.
set -euo pipefail

build_dir=${1:?usage: fxr_bench_report.sh <build dir> [frames]}
frames=${2:-100}
fxr="$build_dir/tools/fxr"
osmesa="$build_dir/tests/bench/fxr_osmesa_torus"
[[ -x $fxr ]] || { echo "no $fxr: build the fxr target first" >&2; exit 1; }
command -v valgrind >/dev/null || { echo "valgrind not found (apt-get install valgrind)" >&2; exit 1; }
((frames >= 2)) || { echo "frames must be at least 2" >&2; exit 1; }

tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

# Total Ir of one callgrind run of the given command line.
ir() {
  local out="$tmp/cg.out"
  valgrind --tool=callgrind --callgrind-out-file="$out" "$@" >"$tmp/stdout" 2>"$tmp/valgrind.log" ||
    { cat "$tmp/valgrind.log" >&2; exit 1; }
  awk '/^(summary|totals):/ {print $2; exit}' "$out"
}

# Ir per frame: per_frame <frames arg position marker> cmd... with FRAMES replaced.
per_frame() {
  local one=() many=()
  for a in "$@"; do
    one+=("${a/FRAMES/1}")
    many+=("${a/FRAMES/$frames}")
  done
  local a b
  a=$(ir "${one[@]}")
  b=$(ir "${many[@]}")
  awk -v a="$a" -v b="$b" -v n="$frames" 'BEGIN {printf "%.0f", (b - a) / (n - 1)}'
}

key() { awk -v k="$1" '$1 == k {print $2}' "$2"; }

declare -A fxr_frame
printf "%-24s %12s %10s %12s %10s %14s\n" renderer "Ir/frame" "Ir/tri" "Ir/covered" "covered" "working bytes"
for scene in torus-2304 demo; do
  "$fxr" bench "$scene" --frames "$frames" >"$tmp/counts"
  tri=$(key triangles_submitted_per_frame "$tmp/counts")
  px=$(key covered_px_per_frame "$tmp/counts")
  mem=$(key memory_working_bytes "$tmp/counts")
  f=$(per_frame "$fxr" bench "$scene" --frames FRAMES)
  fxr_frame[$scene]=$f
  awk -v l="fxr $scene" -v f="$f" -v t="$tri" -v p="$px" -v m="$mem" 'BEGIN {
    printf "%-24s %12.0f %10.1f %12.1f %10.0f %14d\n", l, f, f / t, f / p, p, m }'
  # The same scene in bands of 16 rows: what banding costs, and its working memory.
  "$fxr" bench "$scene" --frames 1 --band-height 16 >"$tmp/counts16"
  mem16=$(key memory_working_bytes "$tmp/counts16")
  f16=$(per_frame "$fxr" bench "$scene" --frames FRAMES --band-height 16)
  awk -v l="fxr $scene bands of 16" -v f="$f16" -v t="$tri" -v p="$px" -v m="$mem16" 'BEGIN {
    printf "%-24s %12.0f %10.1f %12.1f %10.0f %14d\n", l, f, f / t, f / p, p, m }'
  # The compact banded renderer (--compact: bucket byte per vertex, vertex cache), bands of 8.
  "$fxr" bench "$scene" --frames 1 --compact >"$tmp/countsc"
  memc=$(key memory_working_bytes "$tmp/countsc")
  rowsc=$(key band_rows "$tmp/countsc")
  fc=$(per_frame "$fxr" bench "$scene" --frames FRAMES --compact)
  awk -v l="fxr $scene compact $rowsc" -v f="$fc" -v t="$tri" -v p="$px" -v m="$memc" -v x="$f" 'BEGIN {
    printf "%-24s %12.0f %10.1f %12.1f %10.0f %14d   %.2fx the whole frame\n", l, f, f / t, f / p, p, m, f / x }'
done

if [[ -x $osmesa ]]; then
  tri=2304
  "$fxr" bench torus-2304 --frames "$frames" >"$tmp/counts"
  px=$(key covered_px_per_frame "$tmp/counts")
  for driver in llvmpipe softpipe; do
    # Exported, not through env(1): callgrind does not follow an exec by default. Mesa's
    # on-disk shader cache is off: with it, whichever of the two runs finds the cache cold
    # compiles llvmpipe's shaders and the other loads them, so their difference (and the
    # figure, by up to 1 M a frame) depended on what ran on the machine before.
    f=$(export GALLIUM_DRIVER=$driver LP_NUM_THREADS=0 MESA_SHADER_CACHE_DISABLE=true
      per_frame "$osmesa" FRAMES)
    awk -v l="mesa $driver torus-2304" -v f="$f" -v t="$tri" -v p="$px" -v x="${fxr_frame[torus-2304]}" 'BEGIN {
      printf "%-24s %12.0f %10.1f %12.1f %10.0f   fxr is %.2fx fewer\n", l, f, f / t, f / p, p, f / x }'
  done
else
  echo "mesa: skipped ($osmesa not built: install libosmesa6-dev and reconfigure)"
fi
