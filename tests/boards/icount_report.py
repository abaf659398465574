#!/usr/bin/env python3
"""Benchmark (not a test): instructions per frame, per triangle and per covered pixel on QEMU's
MPS2 boards (M3, M4, M7, M33) and RISC-V virt (RV32IMAC) -- the golden frames of tests/golden (torus-2304 and the 3D demo
scene first; --all for every entry) and the firmware's 2D demo -- and flash / RAM use of
every firmware ELF, with the core's share.

With `-icount shift=0` QEMU's virtual time advances one nanosecond per instruction, so the
25 MHz SysTick the MPS2 firmware reads counts one tick per 40 instructions (AN505's 20 MHz
one per 50). The firmware prints SysTick ticks per frame; instructions = ticks * 40 (or 50,
the resolution). A golden
frame's count is the vertex stage plus every band (clear, trivial rejects, clipping, setup,
scan), without the hashing (reported apart). Per triangle divides by the triangles set up
(a triangle spanning k bands is set up k times, so banded rendering shows the per-band
setup cost); per pixel by the covered pixels (fragments, before the depth test).

Sizes: `arm-none-eabi-size -A` per ELF: flash = .text + .ARM.exidx + .data (its load
image), RAM = .data + .bss + .stack; flash split by input object from the linker map:
core = golden_render.o (the core's 3D pipeline for RGB888 + D16, alone in its translation
unit), scenes = the golden set's tables; core RAM = the band, depth and vertex buffers the
core renders into (nm sizes of g_colour, g_depth, g_shaded).

  icount_report.py --fw-dir <build>/firmware/boards [--qemu qemu-system-arm] [--all]
"""
import argparse
import glob
import os
import re
import shutil
import subprocess
import sys

TICK_INSNS = 40  # AN385/386/500: SysTick at 25 MHz, one instruction a nanosecond
# The boards the report runs: firmware name, QEMU machine, core, instructions per tick
# (AN505's SysTick counts its 20 MHz processor clock: 50 instructions a tick; RISC-V's ticks
# are minstret, one an instruction).
BOARDS = (("mps2_an385", "mps2-an385", "M3", 40), ("mps2_an386", "mps2-an386", "M4", 40),
          ("mps2_an500", "mps2-an500", "M7", 40), ("mps2_an505", "mps2-an505", "M33", 50),
          ("riscv_virt", "virt", "RV32IMAC", 1))


def qemu_command(qemu, machine, elf):
    """The frame-report firmware under QEMU, one instruction a nanosecond, semihosting on
    (its output goes to QEMU's stderr); RISC-V virt without OpenSBI. qemu_profile.py runs it
    the same way."""
    bios = ["-bios", "none"] if machine == "virt" else []
    return [qemu, "-M", machine] + bios + [
            "-display", "none", "-monitor", "none", "-serial", "none",
            "-icount", "shift=0", "-semihosting-config", "enable=on,target=native",
            "-no-reboot", "-kernel", elf]


def run_board(qemu, machine, elf, timeout, tick_insns):
    r = subprocess.run(qemu_command(qemu, machine, elf), capture_output=True, text=True,
                       timeout=timeout)
    out = r.stdout + r.stderr
    if r.returncode != 0 or "fxr: done" not in out:
        sys.exit("%s on %s failed (status %d):\n%s" % (elf, machine, r.returncode, out))
    rows = {}
    golden = []
    for line in out.splitlines():
        m = re.match(r"fxr: (\S+) frame (\d+) hash \S+ ticks (\d+) triangles (\d+) "
                     r"fragments (\d+)", line)
        if m:
            rows.setdefault(m.group(1), []).append(
                (int(m.group(3)) * tick_insns, int(m.group(4)), int(m.group(5))))
        g = re.match(r"fxr: golden (\S+) (\S+) hash \S+ ticks (\d+) hash_ticks (\d+) "
                     r"triangles (\d+) fragments (\d+)", line)
        if g:
            golden.append((g.group(1), g.group(2), int(g.group(3)) * tick_insns,
                           int(g.group(4)) * tick_insns, int(g.group(5)), int(g.group(6))))
    return rows, golden


def sizes(size_tool, elf):
    sec = {}
    for line in subprocess.run([size_tool, "-A", elf], capture_output=True, text=True,
                               check=True).stdout.splitlines():
        parts = line.split()
        if len(parts) >= 2 and parts[0].startswith(".") and parts[1].isdigit():
            sec[parts[0]] = int(parts[1])
    flash = sec.get(".text", 0) + sec.get(".ARM.exidx", 0) + sec.get(".data", 0)
    ram = sec.get(".data", 0) + sec.get(".bss", 0) + sec.get(".stack", 0)
    return flash, ram, sec.get(".bss", 0), sec.get(".stack", 0)


def flash_by_object(map_path):
    """Bytes of the .text output section (code + constants) per input object, from the map."""
    groups = {}
    out_section = None
    pending = False
    for line in open(map_path, errors="replace"):
        if re.match(r"^\.[A-Za-z_.]+", line):
            out_section = line.split()[0]
        if out_section != ".text":
            continue
        m = re.match(r"^ (\.(?:text|rodata)\S*)(?:\s+0x[0-9a-f]+\s+0x([0-9a-f]+)\s+(\S+))?\s*$", line)
        if m and m.group(2) is None:
            pending = True
            continue
        m2 = re.match(r"^\s+0x[0-9a-f]+\s+0x([0-9a-f]+)\s+(\S+)\s*$", line)
        if m:
            size, obj = int(m.group(2), 16), m.group(3)
        elif pending and m2:
            size, obj = int(m2.group(1), 16), m2.group(2)
        else:
            pending = False
            continue
        pending = False
        name = os.path.basename(obj)
        if "libgcc" in name:
            key = "libgcc"
        elif re.search(r"_golden_render\.o$", name):
            key = "core"
        elif re.search(r"_golden_frames\.o$", name):
            key = "scenes"
        elif re.search(r"_(main)\.o$", name):
            key = "main"
        elif re.search(r"_(startup_cortex_m|runtime)\.o$", name):
            key = "startup"
        else:
            key = "hal"
        groups[key] = groups.get(key, 0) + size
    return groups


def core_ram(nm_tool, elf):
    """Bytes of the buffers the core renders into (band colour, depth, vertex stage)."""
    total = 0
    out = subprocess.run([nm_tool, "-S", "-C", elf], capture_output=True, text=True,
                         check=True).stdout
    for line in out.splitlines():
        parts = line.split()
        if len(parts) >= 4 and re.search(r"g_(colour|depth|shaded)\b", line):
            total += int(parts[1], 16)
    return total


KEY_FRAMES = ("torus-2304-f0", "torus-2304-f10", "demo-f0", "demo-f5")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--fw-dir", required=True)
    ap.add_argument("--qemu", default="qemu-system-arm")
    ap.add_argument("--timeout", type=float, default=120)
    ap.add_argument("--all", action="store_true", help="every golden frame, not only the key ones")
    a = ap.parse_args()
    qemu = shutil.which(a.qemu)
    if qemu is None:
        sys.exit("%s not found: install qemu-system-arm (tools/apt-packages.txt)" % a.qemu)
    size_tool = shutil.which("arm-none-eabi-size")
    nm_tool = shutil.which("arm-none-eabi-nm")

    results = {}
    qemu_riscv = shutil.which("qemu-system-riscv32")
    if qemu_riscv is None:
        sys.exit("qemu-system-riscv32 not found: install qemu-system-misc (tools/apt-packages.txt)")
    for board, machine, cpu, tick_insns in BOARDS:
        for kind in ("banded", "fullframe"):
            elf = os.path.join(a.fw_dir, "fxr_fw_%s_%s.elf" % (board, kind))
            if not os.path.isfile(elf):
                sys.exit("missing %s (build the fxr_fw_* targets)" % elf)
            image = board.split("_", 1)[1]
            results[(image, cpu, kind)] = run_board(
                qemu_riscv if machine == "virt" else qemu, machine, elf, a.timeout, tick_insns)

    print("== golden frames, RGB888 + D16 (QEMU -icount shift=0; SysTick ticks x 40, x 50 on AN505; minstret on RISC-V)")
    print("banded = 16-row bands, fullframe = one band of the whole frame")
    print("%-10s %-9s %-20s %-8s %11s %9s %8s %6s %6s %10s" % (
        "board", "bands", "frame", "size", "insn/frame", "insn/tri", "insn/px", "tris",
        "px", "hash insn"))
    for (image, cpu, kind), (_, golden) in results.items():
        for name, size, insns, hash_insns, tris, px in golden:
            if a.all or name in KEY_FRAMES:
                print("%-10s %-9s %-20s %-8s %11d %9d %8.1f %6d %6d %10d" % (
                    "%s/%s" % (image, cpu), kind, name, size, insns, insns // max(tris, 1),
                    insns / max(px, 1), tris, px, hash_insns))
    print()
    print("== firmware 2D demo (screen-space triangles), mean over its 8 frames")
    print("%-10s %-9s %-15s %12s %10s %10s %9s %8s" % (
        "board", "bands", "config", "insn/frame", "min", "max", "insn/tri", "insn/px"))
    for (image, cpu, kind), (rows, _) in results.items():
        for config, frames in rows.items():
            insns = [f[0] for f in frames]
            tris = sum(f[1] for f in frames)
            px = sum(f[2] for f in frames)
            print("%-10s %-9s %-15s %12d %10d %10d %9d %8.1f" % (
                "%s/%s" % (image, cpu), kind, config, sum(insns) // len(insns), min(insns),
                max(insns), sum(insns) // max(tris, 1), sum(insns) / max(px, 1)))
    print()
    print("== sizes (bytes): flash = .text+.ARM.exidx+.data, RAM = .data+.bss+.stack")
    print("flash split (.text by object, from the map): core = the 3D pipeline (golden_render.o),")
    print("scenes = the golden set's tables, main = board glue + 2D demo + its core use, hal =")
    print("HAL + SSD0323 driver, startup = vectors + start-up + mem*, libgcc = its helpers;")
    print("core RAM = colour band + depth band + vertex-stage buffer (inline functions shared by")
    print("two objects count where the linker keeps them)")
    print("%-34s %7s %7s %7s %6s | %6s %6s %6s %6s %7s %6s | %8s" % (
        "firmware", "flash", "RAM", ".bss", "stack", "core", "scenes", "main", "hal",
        "startup", "libgcc", "core RAM"))
    for elf in sorted(glob.glob(os.path.join(a.fw_dir, "*.elf"))):
        f, r, bss, stack = sizes(size_tool, elf)
        g = flash_by_object(elf[:-4] + ".map")
        print("%-34s %7d %7d %7d %6d | %6d %6d %6d %6d %7d %6d | %8d" % (
            os.path.basename(elf), f, r, bss, stack, g.get("core", 0), g.get("scenes", 0),
            g.get("main", 0), g.get("hal", 0), g.get("startup", 0), g.get("libgcc", 0),
            core_ram(nm_tool, elf)))


if __name__ == "__main__":
    main()
