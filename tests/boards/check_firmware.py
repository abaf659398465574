#!/usr/bin/env python3
"""boards.firmware_freestanding: every firmware ELF is freestanding (docs/architecture.md):
no floating-point helper, heap, stdio, exit or C++ runtime symbol anywhere in the link
(the same refused patterns as tests/freestanding/check_freestanding.sh), and no start-up
constructors (.init_array / .preinit_array empty).

  check_firmware.py <elf> ...
"""
import re
import shutil
import subprocess
import sys

FORBIDDEN = "|".join([
    r"^__aeabi_[fd]", r"^__aeabi_c[fd]", r"^__aeabi_.*2[fdh]$", r"^__aeabi_h2f",
    r"^__.*(sf|df|tf|hf|xf)[0-9]?$", r"^__(float|fix)", r"^__(extend|trunc)", r"^__pow[isd]",
    r"^(malloc|calloc|realloc|free|_sbrk|sbrk|_malloc_r|_free_r)$",
    r"printf", r"^puts$", r"^putchar$", r"^abort$", r"^exit$", r"^_exit$", r"^atexit$",
    r"^__aeabi_atexit$", r"^__cxa_(?!pure_virtual$)", r"^_Zn[wa]", r"^_Zd[la]",
    r"^__gxx_personality", r"^_Unwind_", r"^__aeabi_unwind_cpp_pr", r"^__dso_handle$",
    r"^__stack_chk", r"^_ZTI", r"^_ZTS",
])


# ELF e_machine -> the prefix of the binutils that read it.
BINUTILS = {0x28: "arm-none-eabi-", 0xF3: "riscv64-unknown-elf-"}


def tools_for(elf):
    """nm and size for the ELF's machine (Arm or RISC-V), or None when not installed."""
    with open(elf, "rb") as f:
        header = f.read(20)
    prefix = BINUTILS.get(int.from_bytes(header[18:20], "little"), "arm-none-eabi-")
    nm = shutil.which(prefix + "nm")
    size = shutil.which(prefix + "size")
    return (nm, size) if nm and size else None


def main():
    failed = False
    for elf in sys.argv[1:]:
        try:
            tools = tools_for(elf)
            if tools is None:
                print("FAIL: %s: its binutils are not installed (gcc-arm-none-eabi, "
                      "gcc-riscv64-unknown-elf)" % elf, file=sys.stderr)
                failed = True
                continue
            nm, size = tools
            syms = subprocess.run([nm, elf], capture_output=True, text=True, check=True).stdout
            secs = subprocess.run([size, "-A", elf], capture_output=True, text=True,
                                  check=True).stdout
        except (OSError, subprocess.CalledProcessError) as e:
            print("FAIL: %s: %s (is the firmware built?)" % (elf, e), file=sys.stderr)
            failed = True
            continue
        names = sorted({l.split()[-1] for l in syms.splitlines() if l.strip()})
        bad = [n for n in names if re.search(FORBIDDEN, n)]
        ctors = [l.split()[0] for l in secs.splitlines()
                 if re.match(r"^\.(init_array|preinit_array|ctors)\s+[1-9]", l)]
        if bad:
            print("FAIL: %s: refused symbols: %s" % (elf, " ".join(bad)), file=sys.stderr)
            failed = True
        if ctors:
            print("FAIL: %s: start-up constructors in %s" % (elf, " ".join(ctors)),
                  file=sys.stderr)
            failed = True
        if not bad and not ctors:
            print("ok: %s" % elf)
    sys.exit(1 if failed else 0)


if __name__ == "__main__":
    main()
