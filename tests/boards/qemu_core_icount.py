#!/usr/bin/env python3
"""Benchmark tool (not a test): each core's instructions for one frame of the two-core
firmware (firmware/boards/mps2_an521, QEMU's mps2-an521, two Cortex-M33), counted from
QEMU's execution log, against one core's for the same frame.

Under `-icount shift=0` QEMU runs the two vCPUs in turn in one thread and both advance the
one virtual clock, so a SysTick read on either core counts both cores' instructions. This
tool counts each vCPU's own: QEMU runs the ELF with `-d in_asm,exec,nochain` (as
qemu_profile.py does), every executed block's "Trace <cpu>: ..." line names its vCPU, and
the blocks between the semihosting calls before and at the frame's line (--line) are
counted instruction by instruction per vCPU and attributed to the ELF's symbols. Functions
matching --exclude (the hashing sink and the line's formatting, which the firmware's
`ticks` leave out) are listed apart, and so is the mailbox's waiting (MailboxWorker::wait on
core 0, MailboxWorker::serve on core 1: the loops around WFE and the job bookkeeping).
--baseline names the same frame's one-core line ("one-core <name>"): its core-0 count is
the one-core figure, and the busier core's share of it is printed; with --baseline-ticks
the figure is that line's ticks * 50 instead (core 1 idles then; the log is read only up to
the two-core line, which the firmware prints first). --check RATIO fails when the busier
core's share is above RATIO (boards.mps2-an521.two_core_share: 0.6).

  qemu_core_icount.py --elf fxr_fw_mps2_an521_banded.elf --line "golden torus-2304-f0 " \
      --baseline "one-core torus-2304-f0 "
"""
import argparse
import bisect
import collections
import os
import re
import shutil
import subprocess
import sys

from icount_report import qemu_command
from qemu_profile import DEFAULT_EXCLUDE, short_name, symbols, trace_segments

TICK_INSNS = 50  # AN521's SysTick counts its 20 MHz clock: 50 instructions a tick
# Apart from the frame's work: qemu_profile's list and the two-core firmware's reporting loops
# (the renders are functions of their own there: render_two_cores, render_one_core).
EXCLUDE = DEFAULT_EXCLUDE + r"|run_golden|SemihostPut"
WAITING = r"MailboxWorker::(wait|serve)"


def printed_lines(args):
    r = subprocess.run(qemu_command(args.qemu, args.machine, args.elf), capture_output=True,
                       text=True, timeout=args.timeout)
    lines = (r.stdout + r.stderr).splitlines()
    if r.returncode != 0 or "fxr: done" not in lines:
        sys.exit("qemu_core_icount: %s on %s failed (status %d); its last lines:\n%s" %
                 (args.elf, args.machine, r.returncode, "\n".join(lines[-5:])))
    return lines


def find(lines, pattern):
    for i, line in enumerate(lines):
        if re.search(pattern, line):
            return i, line
    sys.exit("qemu_core_icount: no printed line matches %r" % pattern)


def count_segments(args, segments):
    """{segment: {cpu: Counter(address -> instructions)}} for the blocks executed between
    semihosting calls segment-1 and segment (segment 0 starts at reset)."""
    trace = trace_segments(qemu_command(args.qemu, args.machine, args.elf), segments,
                           args.timeout, by_cpu=True)
    out = {}
    for s in segments:
        per_cpu = collections.defaultdict(collections.Counter)
        for (cpu, block), n in trace.runs.get(s, {}).items():
            for insn in trace.blocks[block]:
                per_cpu[cpu][insn[0]] += n
        out[s] = per_cpu
    return out


def split(per_address, table, exclude, waiting):
    """(work, waiting, apart) instructions, and the work's functions."""
    starts = [a for a, _ in table]
    per_function = collections.Counter()
    for address, n in per_address.items():
        i = bisect.bisect_right(starts, address) - 1
        per_function[short_name(table[i][1]) if i >= 0 else "?"] += n
    work = collections.Counter()
    wait = apart = 0
    for f, n in per_function.items():
        if waiting.search(f):
            wait += n
        elif exclude.search(f):
            apart += n
        else:
            work[f] += n
    return work, wait, apart


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--elf", required=True)
    p.add_argument("--line", required=True, help="regex of the two-core frame's line")
    p.add_argument("--baseline", help="regex of the same frame's one-core line")
    p.add_argument("--baseline-ticks", action="store_true",
                   help="the one-core figure from the baseline line's ticks, not the log")
    p.add_argument("--check", type=float, help="fail when the busier core's share exceeds it")
    p.add_argument("--machine", default="mps2-an521")
    p.add_argument("--qemu", default="qemu-system-arm")
    p.add_argument("--nm", default="arm-none-eabi-nm")
    p.add_argument("--exclude", default=EXCLUDE)
    p.add_argument("--top", type=int, default=6)
    p.add_argument("--timeout", type=float, default=600)
    args = p.parse_args()
    for tool in (args.qemu, args.nm):
        if shutil.which(tool) is None:
            sys.exit("qemu_core_icount: %s not found (tools/apt-packages.txt)" % tool)
    lines = printed_lines(args)
    if args.check is not None and not args.baseline:
        sys.exit("qemu_core_icount: --check needs --baseline")
    wanted = [find(lines, args.line)]
    if args.baseline and not args.baseline_ticks:
        wanted.append(find(lines, args.baseline))
    counts = count_segments(args, [s for s, _ in wanted])
    table = symbols(args.nm, args.elf)
    exclude, waiting = re.compile(args.exclude), re.compile(WAITING)
    print("%s on %s, instructions by vCPU (QEMU's execution log):" %
          (os.path.basename(args.elf), args.machine))
    figures = []
    for segment, line in wanted:
        print(line)
        per_cpu = counts[segment]
        works = {}
        for cpu in sorted(per_cpu):
            work, wait, apart = split(per_cpu[cpu], table, exclude, waiting)
            works[cpu] = sum(work.values())
            print("  core %d: %10d work  %8d waiting  %8d apart (hashing, the line)" %
                  (cpu, works[cpu], wait, apart))
            for f, n in sorted(work.items(), key=lambda kv: -kv[1])[:args.top]:
                print("          %10d %5.1f%%  %s" % (n, 100.0 * n / max(works[cpu], 1), f))
        ticks = re.search(r" ticks (\d+)", line)
        if ticks:
            print("  the line's ticks * %d = %d; the cores' work adds up to %d" %
                  (TICK_INSNS, int(ticks.group(1)) * TICK_INSNS, sum(works.values())))
        figures.append(works)
    if args.baseline:
        busier = max(figures[0].values())
        if args.baseline_ticks:
            line = find(lines, args.baseline)[1]
            print(line)
            one = int(re.search(r" ticks (\d+)", line).group(1)) * TICK_INSNS
            print("  one core: ticks * %d = %d" % (TICK_INSNS, one))
        else:
            one = figures[1].get(0, 0)
        share = busier / max(one, 1)
        print("busier core %d of one core's %d: %.3f" % (busier, one, share))
        if args.check is not None and share > args.check:
            sys.exit("qemu_core_icount: the busier core runs %.3f of one core's instructions, "
                     "above %.3f" % (share, args.check))


if __name__ == "__main__":
    main()
