#!/usr/bin/env bash
# Byte-identity check for restructuring and optimisation work (not a CTest test): prints the
# FNV-1a hash of 339 frame sets rendered by `fxr bench --hash` (three scenes, every output
# format, bands of 7, 11 and 13 rows, the compact renderer, flat / Phong / perspective
# shading, 97x61 and 640x480 frames, dithering), one line each. Run it with the binary before
# and after a change and compare:
#
#   tests/bench/frame_set_hashes.sh old/tools/fxr > before.txt
#   tests/bench/frame_set_hashes.sh build/default/tools/fxr > after.txt
#   diff before.txt after.txt && echo identical
set -euo pipefail
fxr=${1:?usage: frame_set_hashes.sh <fxr binary>}
hash_of() { "$fxr" bench "$@" --frames 3 --hash | awk '$1 == "hash" {print $2}'; }
for scene in torus-2304 demo shapes; do
  for opts in "" "--band-height 7" "--band-height 13" "--compact" "--shading flat" \
              "--shading phong" "--perspective" "--shading phong --perspective" \
              "--size 97x61" "--size 640x480 --band-height 11"; do
    for fmt in rgb565 rgb565be rgb666 rgb888 xrgb8888 gray8 gray4 ycgco444 ycgco420 \
               ycgco-re ycgco-ro; do
      # shellcheck disable=SC2086 # opts holds several words on purpose
      echo "$scene [$opts] $fmt $(hash_of "$scene" --format "$fmt" $opts)"
    done
  done
  for fmt in rgb565 rgb666 gray4; do
    echo "$scene dither $fmt $(hash_of "$scene" --format "$fmt" --dither)"
  done
done
