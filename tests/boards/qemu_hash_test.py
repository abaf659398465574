#!/usr/bin/env python3
"""boards.mps2-*: run an MPS2 firmware ELF in QEMU with semihosting, and check that the
demo frame hashes it prints equal the host's (fxr_board_frame_hashes), that with --manifest
the golden frames it prints ("fxr: golden <name> <W>x<H> hash 0x<fnv1a64> ...") are exactly
the entries of tests/golden/manifest.txt with their sizes and hashes (and so are its
"fxr: compact ..." lines, the compact banded renderer's; with --compact-only, the
micro:bit's build, only those), with --textured-manifest that its textured frames ("fxr: textured
<name> 240x160 hash 0x<fnv1a64> ...") are the entries of tests/tools/data/textured/manifest.txt,
and that it exits 0.
Timeout on the whole run; QEMU is killed on timeout. A missing qemu-system-arm fails.
"""
import argparse
import difflib
import os
import shutil
import subprocess
import sys


def fail(msg):
    print("FAIL: " + msg, file=sys.stderr)
    sys.exit(1)


def hashes(text):
    out = []
    for line in text.splitlines():
        words = line.split()
        if len(words) >= 6 and words[0] == "fxr:" and words[2] == "frame" and words[4] == "hash":
            out.append(" ".join(words[:6]))
    return out


def golden_lines(text, kind="golden"):
    """(name, size, hash) of the firmware's golden (or compact) lines, in order."""
    out = []
    for line in text.splitlines():
        words = line.split()
        if len(words) >= 6 and words[:2] == ["fxr:", kind] and words[4] == "hash":
            out.append((words[2], words[3], words[5]))
    return out


def manifest_entries(path):
    """(name, size, hash) of the manifest's entries, in order."""
    out = []
    for line in open(path):
        words = line.split("#", 1)[0].split()
        if words:
            if len(words) != 5:
                fail("%s: malformed line: %s" % (path, line.rstrip()))
            out.append((words[0], words[3], words[4]))
    return out


def textured_entries(path):
    """(name, size, hash) of the textured manifest's entries (name hash options...), in order."""
    out = []
    for line in open(path):
        words = line.split("#", 1)[0].split()
        if words:
            if len(words) < 2:
                fail("%s: malformed line: %s" % (path, line.rstrip()))
            out.append((words[0], "240x160", words[1]))
    return out


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--qemu", default="qemu-system-arm")
    ap.add_argument("--machine", required=True)
    ap.add_argument("--bios-none", action="store_true",
                    help="-bios none (RISC-V virt: no OpenSBI, the firmware starts at 0x80000000)")
    ap.add_argument("--elf", required=True)
    ap.add_argument("--host", required=True, help="fxr_board_frame_hashes")
    ap.add_argument("--frames", type=int, default=8)
    ap.add_argument("--timeout", type=float, default=40.0)
    ap.add_argument("--manifest", help="tests/golden/manifest.txt: check the golden frames")
    ap.add_argument("--textured-manifest",
                    help="tests/tools/data/textured/manifest.txt: check the textured frames")
    ap.add_argument("--compact-only", action="store_true",
                    help="the firmware renders the golden set through the compact renderer only")
    a = ap.parse_args()
    qemu = shutil.which(a.qemu)
    if qemu is None:
        fail("%s not found: install it (Debian: qemu-system-arm, qemu-system-misc for RISC-V; "
             "both are in tools/apt-packages.txt)" % a.qemu)
    if not os.path.isfile(a.elf):
        fail("firmware %s not built: it needs arm-none-eabi-gcc/g++ (gcc-arm-none-eabi; RISC-V: "
             "gcc-riscv64-unknown-elf) when CMake configures; then build its target" % a.elf)
    host = subprocess.run([a.host, str(a.frames)], capture_output=True, text=True,
                          timeout=a.timeout)
    if host.returncode != 0:
        fail("host hashes failed:\n" + host.stdout + host.stderr)
    cmd = [qemu, "-M", a.machine] + (["-bios", "none"] if a.bios_none else []) + [
        "-display", "none", "-monitor", "none", "-serial", "none",
        "-semihosting-config", "enable=on,target=native", "-no-reboot", "-kernel", a.elf]
    print("running: " + " ".join(cmd))
    try:
        run = subprocess.run(cmd, stdin=subprocess.DEVNULL, capture_output=True, text=True,
                             timeout=a.timeout)
    except subprocess.TimeoutExpired as e:  # subprocess.run kills QEMU before raising
        def text(b):
            return b.decode(errors="replace") if isinstance(b, bytes) else (b or "")
        fail("QEMU timed out after %.0f s; output so far:\n%s%s"
             % (a.timeout, text(e.stdout), text(e.stderr)))
    # QEMU writes the semihosting console to stderr or stdout depending on its version.
    output = run.stdout + run.stderr
    print(output, end="")
    if run.returncode != 0 or "fxr: done" not in output:
        fail("firmware did not finish cleanly (QEMU exit status %d):\n%s"
             % (run.returncode, output))
    fw, ref = hashes(output), hashes(host.stdout)
    if fw != ref:
        diff = difflib.unified_diff(ref, fw, "host", "firmware", lineterm="")
        fail("frame hashes differ (%d firmware lines, %d host lines):\n%s" % (
            len(fw), len(ref), "\n".join(diff)))
    print("PASS: %d demo frame hashes equal the host's" % len(fw))
    if a.manifest:
        got, want = golden_lines(output), manifest_entries(a.manifest)
        if a.compact_only:
            if got:
                fail("--compact-only, but the firmware printed %d golden lines" % len(got))
        elif got != want:
            diff = difflib.unified_diff(["%s %s %s" % w for w in want],
                                        ["%s %s %s" % g for g in got],
                                        "manifest", "firmware", lineterm="")
            fail("golden frames differ from %s (%d firmware lines, %d entries):\n%s" % (
                a.manifest, len(got), len(want), "\n".join(diff)))
        else:
            print("PASS: %d golden frames hash as %s records" % (len(got), a.manifest))
        # The same frames through the compact banded renderer (16 KB working memory).
        compact = golden_lines(output, "compact")
        if compact != want:
            diff = difflib.unified_diff(["%s %s %s" % w for w in want],
                                        ["%s %s %s" % g for g in compact],
                                        "manifest", "firmware compact", lineterm="")
            fail("compact frames differ from %s (%d firmware lines, %d entries):\n%s" % (
                a.manifest, len(compact), len(want), "\n".join(diff)))
        print("PASS: %d golden frames through the compact renderer hash as %s records"
              % (len(compact), a.manifest))
    if a.textured_manifest:
        got, want = golden_lines(output, "textured"), textured_entries(a.textured_manifest)
        if got != want:
            diff = difflib.unified_diff(["%s %s %s" % w for w in want],
                                        ["%s %s %s" % g for g in got],
                                        "manifest", "firmware", lineterm="")
            fail("textured frames differ from %s (%d firmware lines, %d entries):\n%s" % (
                a.textured_manifest, len(got), len(want), "\n".join(diff)))
        print("PASS: %d textured frames hash as %s records" % (len(got), a.textured_manifest))


if __name__ == "__main__":
    main()
