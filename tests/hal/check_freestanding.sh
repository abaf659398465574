#!/usr/bin/env bash
# Freestanding proof of the HAL: for Cortex-M0+ and Cortex-M4 (Thumb, soft float) compile every
# source of fxr_hal, fxr_mipi_dbi_firmware and fxr_panels plus freestanding_probe.cpp with
# arm-none-eabi-g++ -ffreestanding -fno-exceptions -fno-rtti, link with -nostdlib,
# --gc-sections and -lgcc (memset/memcpy from freestanding_mem.c, as a board supplies them), and
# fail when the link needs anything else, or when any floating-point, heap, stdio, exit or C++
# runtime symbol appears. Prints the probe's code size.
#
#   check_freestanding.sh <this folder> <work dir> <include dir>... -- <source>...
set -euo pipefail
here=$1; work=$2; shift 2
includes=(); sources=()
while [[ $# -gt 0 && $1 != -- ]]; do includes+=("-I$1"); shift; done
shift
sources=("$@")
prefix=arm-none-eabi-
command -v ${prefix}g++ >/dev/null || { echo "FAIL: ${prefix}g++ not found (apt-get install gcc-arm-none-eabi libnewlib-arm-none-eabi)" >&2; exit 1; }
forbidden='^__aeabi_[fd]|^__aeabi_c[fd]|^__.*(sf|df)[0-9]?$|^__(float|fix|extend|trunc)'
forbidden+='|^(malloc|calloc|realloc|free|_sbrk|sbrk|_malloc_r|_free_r)$|^_Zn[wa]|^_Zd[la]'
forbidden+='|^(printf|puts|fwrite|abort|exit|_exit|__cxa_atexit|__cxa_guard_acquire|__cxa_begin_catch|__gxx_personality_v0|_Unwind_)'
status=0
for cpu in cortex-m0plus cortex-m4; do
  dir=$work/$cpu; mkdir -p "$dir"; objs=()
  for src in "${sources[@]}" "$here/freestanding_probe.cpp"; do objs+=("$dir/$(basename "$src").o"); done
  # One compiler per source, as many at a time as there are CPUs.
  printf '%s\n' "${sources[@]}" "$here/freestanding_probe.cpp" |
    xargs -P "$(nproc)" -I{} sh -c '${0}g++ -std=c++17 -Os -mcpu=$1 -mthumb -mfloat-abi=soft \
      -ffreestanding -fno-exceptions -fno-rtti -fno-threadsafe-statics -ffunction-sections \
      -fdata-sections -Wall -Wextra -Werror -Wshadow -Wold-style-cast $2 -c "$3" \
      -o "$4/$(basename "$3").o"' "$prefix" "$cpu" "${includes[*]}" {} "$dir"
  ${prefix}gcc -std=c11 -Os -mcpu=$cpu -mthumb -ffreestanding -fno-tree-loop-distribute-patterns \
    -c "$here/freestanding_mem.c" -o "$dir/mem.o"
  if ! ${prefix}g++ -mcpu=$cpu -mthumb -mfloat-abi=soft -nostdlib -Wl,--gc-sections \
      -Wl,-e,fxr_hal_probe -Wl,-Map,"$dir/probe.map" -o "$dir/probe.elf" "${objs[@]}" "$dir/mem.o" -lgcc \
      2> "$dir/link.log"; then
    echo "FAIL [$cpu]: the bare-metal link needs symbols nothing freestanding provides:" >&2
    grep -E "undefined reference" "$dir/link.log" | sed -E 's/.*undefined reference to/  /' | sort -u >&2
    status=1; continue
  fi
  bad=$(${prefix}nm "$dir/probe.elf" | awk '{print $NF}' | grep -E "$forbidden" || true)
  if [[ -n $bad ]]; then
    echo "FAIL [$cpu]: forbidden symbols in the image:" >&2; echo "$bad" | sed 's/^/  /' >&2; status=1
  fi
  ${prefix}size "$dir/probe.elf" | awk -v cpu=$cpu 'NR==2 {printf "ok [%s]: text %d B, data %d B, bss %d B (bss: two 32 KiB probe buffers)\n", cpu, $1, $2, $3}'
done
exit $status
