#!/usr/bin/env bash
# Freestanding proof of the fxr core: no heap, no libc calls, no floating point, linked with
# -nostdlib (docs/architecture.md, the core layer; docs/contract.md rule 9).
#
#   check_freestanding.sh <this folder> <core include dir> <work dir>
#
# For Cortex-M0+ and Cortex-M4 (Thumb, soft-float ABI) it compiles core_probe.cpp with
# arm-none-eabi-g++ -ffreestanding, links it with -nostdlib, --gc-sections and an explicit
# -lgcc (plus board_mem.c, the memset/memcpy a board supplies), then fails when:
#   * a symbol the probe leaves undefined, or a symbol the link takes from libgcc, is not in
#     allowed_symbols.txt (or is listed there without a reason);
#   * any symbol anywhere is a floating-point helper, heap, stdio, abort/exit or C++ runtime
#     symbol (these are refused even when allow-listed);
#   * the probe or the ELF has a non-empty .data, .bss or static-constructor section (the
#     probe declares no data of its own, so all of it would come from the core).
# Two ELFs per CPU: "all" keeps the three probe configurations, "rgb565" only
# Gouraud/flat + D16 + RGB565 native (what one board configuration costs).
set -euo pipefail

src_dir=$1
include_dir=$2
work_dir=$3
mkdir -p "$work_dir"

prefix=arm-none-eabi-
if ! command -v "${prefix}g++" >/dev/null 2>&1; then
  echo "FAIL: ${prefix}g++ not found. Install the bare-metal toolchain:" >&2
  echo "      sudo apt-get install gcc-arm-none-eabi libnewlib-arm-none-eabi libstdc++-arm-none-eabi-newlib" >&2
  exit 1
fi

cxxflags=(-std=c++17 -Os -ffreestanding -fno-exceptions -fno-rtti -fno-threadsafe-statics
          -nostdlib -ffunction-sections -fdata-sections
          -Wall -Wextra -Werror -Wshadow -Wcast-align -Wold-style-cast -Wnull-dereference)
cflags=(-std=c11 -Os -ffreestanding -fno-tree-loop-distribute-patterns -ffunction-sections
        -Wall -Wextra -Werror)

# Refused whatever the allow-list says (extended regular expressions on symbol names).
forbidden='^__aeabi_[fd]|^__aeabi_c[fd]|^__aeabi_.*2[fdh]$|^__aeabi_h2f|^__.*(sf|df|tf|hf|xf)[0-9]?$'   # soft float
forbidden+='|^__(float|fix)|^__(extend|trunc)|^__pow[isd]'                                 # more soft float
forbidden+='|^(malloc|calloc|realloc|free|_sbrk|sbrk|_malloc_r|_free_r)$'                  # heap
forbidden+='|printf|^puts$|^putchar$|^abort$|^exit$|^_exit$|^atexit$|^__aeabi_atexit$'     # stdio, exit
forbidden+='|^__cxa_|^_Zn[wa]|^_Zd[la]|^__gxx_personality|^_Unwind_|^__aeabi_unwind_cpp_pr' # C++ runtime
forbidden+='|^__dso_handle$|^__stack_chk|^_ZTV|^_ZTI|^_ZTS'                                # vtables, RTTI

# Allow-list: "symbol  # reason"; comment-only and blank lines are skipped.
allowed_file="$src_dir/allowed_symbols.txt"
undocumented=$(grep -Ev '^[[:space:]]*(#|$)' "$allowed_file" | grep -v '#' || true)
if [[ -n $undocumented ]]; then
  echo "FAIL: allow-list entries without a reason in $allowed_file:" >&2
  echo "$undocumented" >&2
  exit 1
fi
allowed=$(grep -Ev '^[[:space:]]*(#|$)' "$allowed_file" | awk '{print $1}' | sort -u)

status=0
fail() {
  echo "FAIL [$cpu]: $*" >&2
  status=1
}

# Print the symbols of list $2 (one a line) that are not allowed, after label $1.
check_allowed() {
  local extra
  extra=$(comm -23 <(sort -u <<<"$2" | sed '/^$/d') <(echo "$allowed"))
  if [[ -n $extra ]]; then
    fail "$1 not in allowed_symbols.txt: $(echo $extra)"
  fi
}

# Fail when a section whose name starts with one of the prefixes has a nonzero size.
check_empty_sections() {
  local file=$1
  local bad
  bad=$("${prefix}size" -A "$file" |
        awk '$1 ~ /^\.(data|bss|init_array|preinit_array|fini_array|ctors|dtors)/ && $2 > 0 {print $1 " (" $2 " bytes)"}')
  if [[ -n $bad ]]; then
    fail "$(basename "$file") has data, bss or constructor sections: $(echo $bad)"
  fi
}

for cpu in cortex-m0plus cortex-m4; do
  target=(-mcpu=$cpu -mthumb -mfloat-abi=soft)
  out="$work_dir/$cpu"
  mkdir -p "$out"
  echo "=== $cpu ==="

  "${prefix}g++" "${target[@]}" "${cxxflags[@]}" -I"$include_dir" -I"$src_dir" \
    -c "$src_dir/core_probe.cpp" -o "$out/core_probe.o"
  "${prefix}gcc" "${target[@]}" "${cflags[@]}" -c "$src_dir/board_mem.c" -o "$out/board_mem.o"

  # (a) What the core needs from outside: the probe object's undefined symbols.
  undefined=$("${prefix}nm" -u "$out/core_probe.o" | awk '{print $NF}')
  echo "undefined in core_probe.o: $(echo $undefined)"
  check_allowed "undefined in core_probe.o:" "$undefined"

  link=("${prefix}g++" "${target[@]}" -nostdlib -Wl,--gc-sections "$out/core_probe.o" "$out/board_mem.o" -lgcc)
  if ! "${link[@]}" -Wl,--entry=fxr_probe_rgb565_d16 -Wl,--undefined=fxr_probe_rgb565be_dither_d16 \
         -Wl,--undefined=fxr_probe_gray4_dither_d16 -Wl,-Map="$out/all.map" -o "$out/all.elf" ||
     ! "${link[@]}" -Wl,--entry=fxr_probe_rgb565_d16 -Wl,-Map="$out/rgb565.map" -o "$out/rgb565.elf"; then
    fail "link with -nostdlib -lgcc failed (messages above)"
    continue
  fi

  # (b) What the link took from libgcc: symbols of the ELF that libgcc.a defines.
  libgcc=$("${prefix}g++" "${target[@]}" -print-libgcc-file-name)
  libgcc_defs=$("${prefix}nm" -g --defined-only "$libgcc" 2>/dev/null | awk 'NF == 3 {print $3}' | sort -u)
  for elf in all rgb565; do
    elf_defs=$("${prefix}nm" -g --defined-only "$out/$elf.elf" | awk '{print $3}' | sort -u)
    from_libgcc=$(comm -12 <(echo "$elf_defs") <(echo "$libgcc_defs"))
    echo "from libgcc into $elf.elf: $(echo $from_libgcc)"
    check_allowed "from libgcc into $elf.elf:" "$from_libgcc"
    check_empty_sections "$out/$elf.elf"
  done
  check_empty_sections "$out/core_probe.o"

  # Refused symbols anywhere: object (defined and undefined) and both ELFs, locals included.
  every=$( { "${prefix}nm" "$out/core_probe.o"; "${prefix}nm" "$out/all.elf"; "${prefix}nm" "$out/rgb565.elf"; } |
           awk '{print $NF}' | sort -u)
  refused=$(grep -E "$forbidden" <<<"$every" || true)
  if [[ -n $refused ]]; then
    fail "forbidden symbols (floating point, heap, stdio, exit or C++ runtime): $(echo $refused)"
  fi

  echo "sizes (core_probe.o = the core's three configurations; all.elf adds libgcc and board_mem;"
  echo "       rgb565.elf = Gouraud/flat + D16 + RGB565 native alone):"
  "${prefix}size" "$out/core_probe.o" "$out/all.elf" "$out/rgb565.elf"

  # The flash goal: one Cortex-M0+ board configuration (Gouraud +
  # D16 + RGB565 at -Os) fits in 16 KB of .text.
  if [[ $cpu == cortex-m0plus ]]; then
    text=$("${prefix}size" -A "$out/rgb565.elf" | awk '$1 == ".text" {print $2}')
    if ((text > 16384)); then
      fail "cortex-m0plus rgb565.elf .text is $text bytes, over the 16384-byte flash budget"
    else
      echo "cortex-m0plus rgb565.elf .text $text of 16384 bytes"
    fi
  fi
done

if [[ $status -ne 0 ]]; then
  echo "freestanding check FAILED" >&2
else
  echo "freestanding check passed"
fi
exit $status
