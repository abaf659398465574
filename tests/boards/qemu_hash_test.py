#!/usr/bin/env python3
"""boards.mps2-*: run an MPS2 firmware ELF in QEMU with semihosting, and check that the
frame hashes it prints equal the host's (fxr_board_frame_hashes) and that it exits 0.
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


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--qemu", default="qemu-system-arm")
    ap.add_argument("--machine", required=True)
    ap.add_argument("--elf", required=True)
    ap.add_argument("--host", required=True, help="fxr_board_frame_hashes")
    ap.add_argument("--frames", type=int, default=8)
    ap.add_argument("--timeout", type=float, default=40.0)
    a = ap.parse_args()
    qemu = shutil.which(a.qemu)
    if qemu is None:
        fail("%s not found: install it (Debian: apt-get install qemu-system-arm; it is in "
             "tools/apt-packages.txt)" % a.qemu)
    if not os.path.isfile(a.elf):
        fail("firmware %s not built: it needs arm-none-eabi-gcc/g++ (gcc-arm-none-eabi) when "
             "CMake configures; then build its target" % a.elf)
    host = subprocess.run([a.host, str(a.frames)], capture_output=True, text=True,
                          timeout=a.timeout)
    if host.returncode != 0:
        fail("host hashes failed:\n" + host.stdout + host.stderr)
    cmd = [qemu, "-M", a.machine, "-display", "none", "-monitor", "none", "-serial", "none",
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
    print("PASS: %d frame hashes equal the host's" % len(fw))


if __name__ == "__main__":
    main()
