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
core = golden_render.o + compact_render.o (the core's 3D pipeline for RGB888 + D16, both
paths, each alone in its translation unit), scenes = the golden set's tables; core RAM = the
band, depth and vertex buffers the core renders into and the compact workspace (nm sizes of
g_colour, g_depth, g_shaded, g_compact).

Cycles (--cycle-frames, default torus-2304-f0; "none" for none): each ELF runs once more
with the firmware's frame filter (only those frames) under `-d in_asm,exec,nochain` (qemu_profile.trace_segments), and each key
frame's executed instructions, without the hashing and the line's formatting, are costed with
the core's documented instruction timings (cycle_model.py states the table and its sources):
an estimate, next to the instruction count.

  icount_report.py --fw-dir <build>/firmware/boards [--qemu qemu-system-arm] [--all]
                   [--cycle-frames torus-2304-f0,demo-f0 | none]
"""
import argparse
import bisect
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
# The micro:bit (Cortex-M0, SysTick on the 16 MHz processor clock: 62.5 instructions a tick)
# runs the compact build only (the golden set through the compact renderer, bands of 4).
BOARDS += (("microbit", "microbit", "M0", 62.5),)
KINDS = {"microbit": ("compact",)}  # firmware variants the report runs; default below
DEFAULT_KINDS = ("banded", "fullframe")
# The 32-bit profile's builds (S = 4, docs/contract.md rule 12), on the boards that have them.
KINDS_32 = {"mps2_an386": ("p32_banded", "p32_fullframe"),
            "mps2_an505": ("p32_banded", "p32_fullframe"),
            "riscv_virt": ("p32_banded", "p32_fullframe"), "microbit": ("p32_compact",)}
# Instructions per frame of torus-2304 frame 0 that the microcontroller profile aims at:
# (whole frame, banded in at most 32 KB of working RAM), by core.
GOALS = {"M4": (1.15e6, 1.4e6), "M0": (2.3e6, 2.8e6), "M33": (1.15e6, 1.4e6),
         "RV32IMAC": (1.5e6, 1.8e6)}


def goal_table(results, cycles):
    """torus-2304 frame 0 by core and profile against GOALS: the whole frame, 16-row bands
    and the compact renderer (bands of 4 rows, its working RAM within 16 KB), each as
    instructions and, where estimated, cycles."""
    def figure(image, cpu, kind, kind_of_pass):
        for pass_, name, _, insns, _, _, _ in results.get((image, cpu, kind), ({}, []))[1]:
            if name == "torus-2304-f0" and pass_ == kind_of_pass:
                est = cycles.get((image, cpu, kind), {}).get((pass_, name))
                return "%.2f M" % (insns / 1e6) + (" (%.2f Mc)" % (est[0] / 1e6) if est else "")
        return "-"
    print("== torus-2304 frame 0 (320x240 RGB888 + D16) against the goals: instructions per "
          "frame (estimated cycles)")
    print("%-16s %-8s %-22s %-22s %-22s %-10s %-10s" % (
        "board/core", "profile", "whole frame", "16-row bands", "compact (<= 16 KB)",
        "goal whole", "goal band"))
    for image, cpu in sorted({(i, c) for i, c, _ in results}):
        compact_kind = "compact" if image == "microbit" else "fullframe"
        for profile, prefix in (("64", ""), ("32", "p32_")):
            row = [figure(image, cpu, prefix + "fullframe", "golden"),
                   figure(image, cpu, prefix + "banded", "golden"),
                   figure(image, cpu, prefix + compact_kind, "compact")]
            if row == ["-"] * 3:
                continue
            goal = GOALS.get(cpu)
            print("%-16s %-8s %-22s %-22s %-22s %-10s %-10s" % (
                "%s/%s" % (image, cpu), profile, row[0], row[1], row[2],
                "%.2f M" % (goal[0] / 1e6) if goal else "-",
                "%.2f M" % (goal[1] / 1e6) if goal else "-"))
    print()
TICK_INSNS_BY_MACHINE = {machine: tick for _, machine, _, tick in BOARDS}


def qemu_command(qemu, machine, elf, frames=()):
    """The frame-report firmware under QEMU, one instruction a nanosecond, semihosting on
    (its output goes to QEMU's stderr); RISC-V virt without OpenSBI. qemu_profile.py runs it
    the same way. `frames`: golden frame names for the firmware's frame filter (only those
    frames, no demo frames)."""
    bios = ["-bios", "none"] if machine == "virt" else []
    semihosting = "enable=on,target=native" + "".join(
        ",arg=" + a for a in (("fxr",) + tuple(frames) if frames else ()))
    return [qemu, "-M", machine] + bios + [
            "-display", "none", "-monitor", "none", "-serial", "none",
            "-icount", "shift=0", "-semihosting-config", semihosting,
            "-no-reboot", "-kernel", elf]


GOLDEN_LINE = (r"fxr: (golden|compact) (\S+) (\S+) hash \S+ (?:ram \d+ )?ticks (\d+) "
               r"(?:hash_ticks (\d+) )?(?:misses \d+ )?triangles (\d+) fragments (\d+)")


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
        g = re.match(GOLDEN_LINE, line)
        if g:
            golden.append((g.group(1), g.group(2), g.group(3), int(int(g.group(4)) * tick_insns),
                           int(int(g.group(5) or 0) * tick_insns), int(g.group(6)),
                           int(g.group(7))))
    return rows, golden


def estimate_cycles(qemu, machine, cpu, elf, frames, timeout):
    """{(pass, frame name): (estimated cycles, instructions, MULS count)} for the golden and
    compact lines of `frames`: a run with the firmware's frame filter to find the lines, then
    the same run traced (qemu_profile.trace_segments) and each line's segment costed by
    cycle_model, without the hashing and the line's formatting (as the ticks)."""
    import cycle_model
    import qemu_profile
    cmd = qemu_command(qemu, machine, elf, frames)
    r = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout)
    lines = (r.stdout + r.stderr).splitlines()
    wanted = {}
    for i, line in enumerate(lines):
        g = re.match(GOLDEN_LINE, line)
        if g:
            wanted[i + qemu_profile.SEMIHOST_CALLS_BEFORE] = (g.group(1), g.group(2))
    if r.returncode != 0 or not wanted:
        sys.exit("%s on %s with frames %s failed:\n%s" % (elf, machine, frames, "\n".join(lines)))
    isa = "rv" if cpu.startswith("RV") else "arm"
    core = "RV" if isa == "rv" else cpu

    def ends_in_branch(insns):
        return bool(insns) and cycle_model.block_cost(isa, core, insns[-1:])[3]

    trace = qemu_profile.trace_segments(cmd, wanted.keys(), timeout, ends_in_branch)
    nm = shutil.which("riscv64-unknown-elf-nm" if isa == "rv" else "arm-none-eabi-nm")
    table = qemu_profile.symbols(nm, elf)
    starts = [a for a, _ in table]
    exclude = re.compile(qemu_profile.DEFAULT_EXCLUDE)
    costs = {}
    out = {}
    for segment, key in wanted.items():
        cycles = insns = muls = 0
        for block, n in trace.runs[segment].items():
            if block not in costs:
                body = trace.blocks[block]
                i = bisect.bisect_right(starts, body[0][0]) - 1 if body else -1
                apart = i >= 0 and exclude.search(qemu_profile.short_name(table[i][1]))
                costs[block] = (None if apart else cycle_model.block_cost(isa, core, body))
            cost = costs[block]
            if cost is None:
                continue
            cycles += n * cost[0]
            insns += n * len(trace.blocks[block])
            muls += n * cost[2].get("mul", 0)
        for (block, following), n in trace.successors[segment].items():
            cost = costs.get(block)
            body = trace.blocks[following]
            if cost is not None and cost[3] and body and body[0][0] != cost[4]:
                cycles += n * cost[1]  # the conditional branch was taken
        out[key] = (cycles, insns, muls)
    return out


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
        elif re.search(r"_(golden|compact)_render\.o$", name):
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
        if len(parts) >= 4 and re.search(r"g_(colour|depth|shaded|compact)\b", line):
            total += int(parts[1], 16)
    return total


KEY_FRAMES = ("torus-2304-f0", "torus-2304-f10", "demo-f0", "demo-f5")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--fw-dir", required=True)
    ap.add_argument("--qemu", default="qemu-system-arm")
    ap.add_argument("--timeout", type=float, default=120)
    ap.add_argument("--all", action="store_true", help="every golden frame, not only the key ones")
    ap.add_argument("--profile", choices=("64", "32", "both"), default="both",
                    help="which numeric profile's builds to run (default both)")
    ap.add_argument("--cycle-frames", default="torus-2304-f0",
                    help="comma-separated golden frames whose cycles are estimated (each ELF "
                         "runs them traced: ~5 s a frame on the MPS2 boards, ~25 s on the "
                         "micro:bit); 'none' for no estimates")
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
    cycles = {}
    for board, machine, cpu, tick_insns in BOARDS:
        kinds = (KINDS.get(board, DEFAULT_KINDS) if a.profile != "32" else ()) + (
            KINDS_32.get(board, ()) if a.profile != "64" else ())
        for kind in kinds:
            elf = os.path.join(a.fw_dir, "fxr_fw_%s_%s.elf" % (board, kind))
            if not os.path.isfile(elf):
                sys.exit("missing %s (build the fxr_fw_* targets)" % elf)
            image = board.split("_", 1)[-1]
            emulator = qemu_riscv if machine == "virt" else qemu
            results[(image, cpu, kind)] = run_board(emulator, machine, elf, a.timeout,
                                                    tick_insns)
            if a.cycle_frames != "none":
                cycles[(image, cpu, kind)] = estimate_cycles(
                    emulator, machine, cpu, elf, a.cycle_frames.split(","), a.timeout)

    print("== golden frames, RGB888 + D16 (QEMU -icount shift=0; SysTick ticks x 40, x 50 on AN505, x 62.5 on the micro:bit; minstret on RISC-V)")
    print("banded = 16-row bands, fullframe = one band of the whole frame; pass golden = the")
    print("vertex stage into ShadedVertex, compact = the compact renderer (bands of 4 rows);")
    print("est cycles: the frame's executed instruction mix costed with the core's documented")
    print("timings (tests/boards/cycle_model.py; an estimate), CPI = est cycles / instructions,")
    print("muls = MULS executed (M0: +31 cycles each on the small multiplier)")
    print("%-13s %-9s %-7s %-20s %-8s %11s %11s %5s %9s %8s %6s %6s %10s %7s" % (
        "board", "bands", "pass", "frame", "size", "insn/frame", "est cycles", "CPI",
        "insn/tri", "insn/px", "tris", "px", "hash insn", "muls"))
    for (image, cpu, kind), (_, golden) in results.items():
        for kind_of_pass, name, size, insns, hash_insns, tris, px in golden:
            if a.all or name in KEY_FRAMES:
                est = cycles.get((image, cpu, kind), {}).get((kind_of_pass, name))
                print("%-13s %-9s %-7s %-20s %-8s %11d %11s %5s %9d %8.1f %6d %6d %10d %7s" % (
                    "%s/%s" % (image, cpu), kind, kind_of_pass, name, size, insns,
                    "%d" % est[0] if est else "-",
                    "%.2f" % (est[0] / max(est[1], 1)) if est else "-", insns // max(tris, 1),
                    insns / max(px, 1), tris, px, hash_insns, "%d" % est[2] if est else "-"))
    print()
    goal_table(results, cycles)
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
    print("flash split (.text by object, from the map): core = the 3D pipeline (golden_render.o")
    print("+ compact_render.o),")
    print("scenes = the golden set's tables, main = board glue + 2D demo + its core use, hal =")
    print("HAL + SSD0323 driver, startup = vectors + start-up + mem*, libgcc = its helpers;")
    print("core RAM = colour band + depth band + vertex-stage buffer + compact workspace (inline functions shared by")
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
