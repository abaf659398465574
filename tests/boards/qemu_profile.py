#!/usr/bin/env python3
"""Benchmark tool (not a test): where one firmware frame's instructions go, by function, on
QEMU's MPS2 boards.

icount_report.py gives a frame's instructions from SysTick (ticks * 40 under
`-icount shift=0`; 62.5 on the micro:bit, one tick an instruction on RISC-V); this splits the
same frame by function. QEMU runs the ELF twice: once plainly, to find the semihosting line that reports the frame (the first matching --line),
then with `-d in_asm,exec,nochain`, which logs every translated block's instructions and
every execution of a block. The log is read from a pipe as QEMU writes it (a whole run logs
gigabytes), split at each executed semihosting call (BKPT 0xAB: one per printed line), and
the segment that ends with the frame's line is counted instruction by instruction and
attributed to the ELF's symbols (arm-none-eabi-nm -n).

Functions matching --exclude (default: the golden loop's hashing and the line's formatting,
which the firmware's `ticks` leaves out) are listed apart. --check PCT compares the rest
with the line's `ticks` * instructions a tick and fails when they differ by more than PCT %
plus one tick: the two counts come from different mechanisms (the log's blocks, the SysTick), so their
agreement checks this script.

  qemu_profile.py --elf ELF --line REGEX [--machine mps2-an386] [--top N] [--check PCT]
                  [--frames torus-2304-f0,...]
"""
import argparse
import bisect
import collections
import os
import re
import shutil
import subprocess
import sys
import threading

from cycle_model import parse_in_asm
from icount_report import TICK_INSNS_BY_MACHINE, qemu_command

DEFAULT_EXCLUDE = r"TimedHash|report_frame|TextOut|hex64|^main$"


# Semihosting calls the firmware makes before its first printed line (SYS_GET_CMDLINE, the
# frame filter of frame_report/main.cpp): printed line i is call i + SEMIHOST_CALLS_BEFORE.
SEMIHOST_CALLS_BEFORE = 1


def find_line(args):
    """Index of the semihosting call that prints the first line matching args.line."""
    r = subprocess.run(qemu_command(args.qemu, args.machine, args.elf, args.frames), capture_output=True,
                       text=True, timeout=args.timeout)
    out = r.stdout + r.stderr  # QEMU writes semihosting output to stderr
    lines = out.splitlines()
    if r.returncode != 0 or "fxr: done" not in lines:
        sys.exit("qemu_profile: %s on %s failed (status %d); its last lines:\n%s" %
                 (args.elf, args.machine, r.returncode, "\n".join(lines[-5:])))
    for i, line in enumerate(lines):
        if re.search(args.line, line):
            return i + SEMIHOST_CALLS_BEFORE, line
    sys.exit("qemu_profile: no line of %s matches %r" % (args.elf, args.line))


class Trace:
    """What trace_segments() read: blocks[b] = the translated block's instructions as
    (address, size, mnemonic, operands); runs[s][b] = executions of block b in segment s;
    successors[s][(b, c)] = how often block c ran right after block b, for the blocks b
    ending in a branch (ends_in_branch[b])."""

    def __init__(self):
        self.blocks = []
        self.runs = {}
        self.successors = {}


def trace_segments(cmd, segments, timeout, branch_ends=None, by_cpu=False):
    """Runs `cmd` (a qemu_command) with `-d in_asm,exec,nochain` and records, for each
    segment in `segments` (segment s: the instructions between semihosting calls s - 1 and
    s; segment 0 starts at reset), how often each translated block ran. With branch_ends (a
    function of a block's instruction list: does it end in a conditional branch?) it also
    records those blocks' successors, from which taken branches follow. With by_cpu the runs
    are counted per vCPU: runs[s][(cpu, b)] (qemu_core_icount.py, two cores)."""
    segments = set(segments)
    trace = Trace()
    blocks = trace.blocks
    semihost = []    # translated block -> ends in BKPT 0xAB (Arm) or the RISC-V sequence
    watched = []     # translated block -> successors recorded
    by_host = {}     # host code address of a translation -> its block
    calls = 0
    last = max(segments)
    pending = None
    runs = trace.runs.setdefault(0, {}) if 0 in segments else None
    successors = trace.successors.setdefault(0, {}) if 0 in segments else None
    previous = -1
    # The log goes to QEMU's stdout, a pipe read as it is written (a whole run logs
    # gigabytes); the watchdog ends a run that hangs, and its end ends the reading.
    proc = subprocess.Popen(cmd + ["-d", "in_asm,exec,nochain", "-D", "/dev/stdout"],
                            stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True,
                            errors="replace")
    timed_out = threading.Event()

    def stop():
        timed_out.set()
        proc.kill()

    watchdog = threading.Timer(timeout, stop)
    watchdog.start()
    try:
        for line in proc.stdout:
            if line.startswith("Trace "):
                # "Trace 0: 0x7f... [flags/pc/...] symbol": the host address names the
                # translation, which in_asm printed just before its first run.
                words = line.split()
                host = words[2]
                if pending is not None:
                    by_host[host] = pending
                    watched.append(branch_ends is not None and branch_ends(blocks[pending]))
                    pending = None
                block = by_host[host]
                if runs is not None:
                    key = (int(words[1].rstrip(":")), block) if by_cpu else block
                    runs[key] = runs.get(key, 0) + 1
                    if previous >= 0 and watched[previous]:
                        key = (previous, block)
                        successors[key] = successors.get(key, 0) + 1
                    previous = block
                if semihost[block]:
                    calls += 1
                    if calls > last:
                        break
                    runs = trace.runs.setdefault(calls, {}) if calls in segments else None
                    successors = (trace.successors.setdefault(calls, {})
                                  if calls in segments else None)
                    previous = -1
            elif line.startswith("0x"):
                insn = parse_in_asm(line)
                blocks[-1].append(insn)
                if insn[2] in ("bkpt", "ebreak") and (insn[2] == "ebreak" or "0xab" in line):
                    semihost[-1] = True
            elif line.startswith("IN:"):
                blocks.append([])
                semihost.append(False)
                pending = len(blocks) - 1
    finally:
        watchdog.cancel()
        proc.kill()
        proc.wait()
    if timed_out.is_set():
        sys.exit("qemu_profile: not done within %g s (--timeout), after %d semihosting calls"
                 % (timeout, calls))
    if calls <= last:
        sys.exit("qemu_profile: the log ended after %d semihosting calls, before call %d" %
                 (calls, last + 1))
    return trace


def count_segment(args, segment):
    """Instructions executed per guest address between semihosting calls segment-1 and
    segment (segment 0 starts at reset)."""
    trace = trace_segments(qemu_command(args.qemu, args.machine, args.elf, args.frames), [segment],
                           args.timeout)
    per_address = collections.Counter()
    text = {}
    for block, n in trace.runs[segment].items():
        for insn in trace.blocks[block]:
            per_address[insn[0]] += n
            text[insn[0]] = "%s %s" % (insn[2], insn[3])
    return per_address, text


def symbols(nm, elf):
    table = []
    out = subprocess.run([nm, "-n", "-C", elf], capture_output=True, text=True, check=True)
    for line in out.stdout.splitlines():
        parts = line.split(" ", 2)
        if len(parts) == 3 and parts[1] in "tTwW":
            table.append((int(parts[0], 16) & ~1, parts[2]))  # Thumb bit cleared
    return table


def short_name(name, width=110):
    """The function's name with its template and parameter lists elided."""
    out, depth = [], 0
    for ch in name:
        if ch in "<(":
            if depth == 0:
                out.append(ch + "..")
            depth += 1
        elif ch in ">)":
            depth -= 1
            if depth == 0:
                out.append(ch)
        elif depth == 0:
            out.append(ch)
    s = "".join(out)
    return s if len(s) <= width else s[:width - 3] + "..."


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--elf", required=True)
    p.add_argument("--line", required=True, help="regex of the frame's semihosting line")
    p.add_argument("--machine", default="mps2-an386")
    p.add_argument("--qemu", default="qemu-system-arm")
    p.add_argument("--nm", default="arm-none-eabi-nm")
    p.add_argument("--exclude", default=DEFAULT_EXCLUDE,
                   help="regex of functions outside the frame's ticks")
    p.add_argument("--top", type=int, default=25)
    p.add_argument("--frames", type=lambda v: tuple(v.split(",")) if v else (), default=(),
                   help="comma-separated golden frames for the firmware's frame filter (a "
                        "shorter run: only those frames)")
    p.add_argument("--check", type=float, help="fail beyond PCT %% of ticks * 40")
    p.add_argument("--timeout", type=float, default=300)
    p.add_argument("--annotate", metavar="REGEX",
                   help="also list the instructions of the functions matching REGEX (their "
                        "demangled names) with how often each ran, in address order")
    args = p.parse_args()
    for tool in (args.qemu, args.nm):
        if shutil.which(tool) is None:
            sys.exit("qemu_profile: %s not found (tools/apt-packages.txt lists its package)" %
                     tool)
    segment, frame_line = find_line(args)
    per_address, text = count_segment(args, segment)
    table = symbols(args.nm, args.elf)
    starts = [a for a, _ in table]
    per_function = collections.Counter()
    for address, n in per_address.items():
        i = bisect.bisect_right(starts, address) - 1
        per_function[table[i][1] if i >= 0 else "?"] += n
    if args.annotate:
        wanted = re.compile(args.annotate)
        for address in sorted(per_address):
            i = bisect.bisect_right(starts, address) - 1
            if i >= 0 and wanted.search(table[i][1]):
                print("%12d  %08x  %s" % (per_address[address], address, text[address]))
    exclude = re.compile(args.exclude)
    measured = {f: n for f, n in per_function.items() if not exclude.search(short_name(f))}
    apart = {f: n for f, n in per_function.items() if f not in measured}
    total = sum(measured.values())
    print("%s on %s: %s" % (os.path.basename(args.elf), args.machine, frame_line))
    print("%12s %6s  %s" % ("instructions", "share", "function"))
    for f, n in sorted(measured.items(), key=lambda kv: -kv[1])[:args.top]:
        print("%12d %5.1f%%  %s" % (n, 100.0 * n / total, short_name(f)))
    print("%12d 100.0%%  in all (%d functions)" % (total, len(measured)))
    for f, n in sorted(apart.items(), key=lambda kv: -kv[1]):
        print("%12d  apart: %s" % (n, short_name(f)))
    ticks = re.search(r" ticks (\d+)", frame_line)
    if ticks:
        tick_insns = TICK_INSNS_BY_MACHINE.get(args.machine, 40)
        expected = int(int(ticks.group(1)) * tick_insns)
        diff = total - expected
        print("ticks * %g = %d; the profile differs by %+d (%+.3f %%)" %
              (tick_insns, expected, diff, 100.0 * diff / expected))
        if args.check is not None and abs(diff) > expected * args.check / 100.0 + tick_insns:
            sys.exit("qemu_profile: %d profiled against %d from the ticks: more than %.2f %% "
                     "apart" % (total, expected, args.check))
    elif args.check is not None:
        sys.exit("qemu_profile: the line has no ticks to check against")


if __name__ == "__main__":
    main()
