"""Cycle estimates from an executed instruction mix (used by icount_report.py).

QEMU counts instructions, not cycles. This module turns the instructions a frame executed
(qemu_profile.trace_segments: every translated block's instructions and how often each block
ran, and where each block that ends in a branch went next) into an estimate of the cycles the
documented instruction timings of a core give for them: each instruction's class (below) and
its table cost, a conditional branch taken or not from the block that ran after it, the
register count of LDM/STM/PUSH/POP. Zero wait states, no interrupts, no bus contention;
address-generation interlocks and the M7's dual issue are not modelled. An estimate, not a
measurement.

Timings (cycles; P = pipeline refill, 1..3 on Cortex-M3/M4 by the TRMs, taken here as 2;
N = registers in the list):

| class | Cortex-M0 | Cortex-M3 | Cortex-M4 (M7, M33) | RV32 (CV32E40P) |
|---|---|---|---|---|
| data processing, IT, misc | 1 | 1 | 1 | 1 |
| MUL/MULS/MLA/MLS | 1 | 1 (MLA/MLS 2) | 1 | 1 (MULH* 5) |
| UMULL/SMULL, UMLAL/SMLAL | - | 4, 6 (3..5, 4..7) | 1 | - |
| SDIV/UDIV (DIV/REM) | - | 7 (2..12) | 7 (2..12) | 19 (3..35) |
| load single | 2 | 2, 1 after a load/store | 2, 1 after a load/store | 1, +1 if the next uses it |
| store single | 2 | 1 | 1 | 1 |
| LDRD/STRD | - | 3 | 3 | - |
| LDM/STM/PUSH/POP | 1+N | 1+N | 1+N | - |
| POP/LDM with PC | 4+N | 1+N+P | 1+N+P | - |
| branch taken (B, B<c>, CBZ, BX, BLX, MOV/ADD PC) | 3 | 1+P | 1+P | 3 (jumps 2) |
| BL | 4 | 1+P | 1+P | 2 (JAL) |
| conditional branch not taken | 1 | 1 | 1 | 1 |
| TBB/TBH, LDR PC | - | 2+P | 2+P | - |
| MRS/MSR | 4 | 1 | 1 | CSR counters 4 |

Sources: Cortex-M0 TRM (DDI 0432C) table 3-1 (MULS is 1 or 32 cycles as the chip's
integrator chose the fast or the small multiplier: the table takes the fast one; with the
small one add 31 cycles per MULS, whose count the report prints); Cortex-M3 TRM
(DDI 0337) and Cortex-M4 TRM (DDI 0439) table 3-1 "instruction set summary" and its notes
(neighbouring load/store singles pipeline; STR Rx,[Ry,#imm] is one cycle); the M7 and M33
TRMs give no per-instruction table, so the M4's is used (for the dual-issue M7 an upper
bound); RISC-V: the OpenHW CV32E40P user manual, "pipeline details" (a 4-stage in-order
RV32IMC core of the ESP32-C3's class; divide 3..35 cycles by the divisor's leading zeros,
taken as 19).
"""
import re

CONDITIONS = {"eq", "ne", "cs", "hs", "cc", "lo", "mi", "pl", "vs", "vc", "hi", "ls", "ge",
              "lt", "gt", "le"}
ARM_KNOWN = {
    "mov", "movs", "mvn", "mvns", "add", "adds", "adc", "adcs", "sub", "subs", "sbc", "sbcs",
    "rsb", "rsbs", "and", "ands", "orr", "orrs", "eor", "eors", "bic", "bics", "cmp", "cmn",
    "tst", "teq", "lsl", "lsls", "lsr", "lsrs", "asr", "asrs", "ror", "rors", "ldr", "ldrb",
    "ldrh", "ldrsb", "ldrsh", "str", "strb", "strh", "mul", "muls", "mla", "mls", "orn",
    "ubfx", "sbfx", "bfi", "bfc", "clz", "uxtb", "uxth", "sxtb", "sxth", "rev", "rev16",
    "revsh", "ssat", "usat", "ldrd", "strd", "umull", "smull", "umlal", "smlal", "sdiv", "udiv",
}
# (class, cycles) per core for the fixed-cost classes; the variable ones are in cycles_of().
ARM_TABLES = {
    "M0": {"alu": 1, "mul": 1, "mla": 1, "mull": 1, "mlal": 1, "div": 1, "load": 2,
           "store": 2, "dual": 3, "misc": 1, "sysreg": 4},
    "M3": {"alu": 1, "mul": 1, "mla": 2, "mull": 4, "mlal": 6, "div": 7, "load": 2,
           "store": 1, "dual": 3, "misc": 1, "sysreg": 1},
    "M4": {"alu": 1, "mul": 1, "mla": 1, "mull": 1, "mlal": 1, "div": 7, "load": 2,
           "store": 1, "dual": 3, "misc": 1, "sysreg": 1},
}
ARM_TABLES["M7"] = ARM_TABLES["M4"]
ARM_TABLES["M33"] = ARM_TABLES["M4"]
REFILL = 2  # P of the Cortex-M3/M4 TRMs (1..3)

RV_BRANCHES = {"beq", "bne", "blt", "bge", "bltu", "bgeu", "beqz", "bnez", "blez", "bgez",
               "bltz", "bgtz", "bgt", "ble", "bgtu", "bleu"}
RV_JUMPS = {"j", "jal", "jr", "jalr", "ret", "call", "tail"}
RV_LOADS = {"lw", "lh", "lhu", "lb", "lbu"}
RV_STORES = {"sw", "sh", "sb"}


def parse_in_asm(line):
    """(address, size in bytes, mnemonic, operands) of an in_asm line
    "0x00000a3c:  d1f4       bne      #0xa28" (a 32-bit Thumb encoding prints as two
    halfwords; RISC-V as 8 or 4 hex digits)."""
    head, _, rest = line.partition(":")
    words = rest.split()
    size = 0
    i = 0
    while i < len(words) and re.fullmatch(r"[0-9a-f]{4}|[0-9a-f]{8}", words[i]) and size < 4:
        size += len(words[i]) // 2
        i += 1
    mnemonic = words[i] if i < len(words) else ""
    operands = " ".join(words[i + 1:])
    return int(head[2:], 16), size, mnemonic, operands


def register_count(operands):
    m = re.search(r"\{([^}]*)\}", operands)
    if not m:
        return 1
    n = 0
    for part in m.group(1).split(","):
        part = part.strip()
        r = re.fullmatch(r"r(\d+)-r(\d+)", part)
        n += int(r.group(2)) - int(r.group(1)) + 1 if r else 1
    return n


def arm_class(mnemonic, operands):
    """(kind, n): kind one of the table's classes, or "branch" (always taken), "cond"
    (conditional branch), "bl", "multi" (N registers), "multi_pc", "table" (TBB/TBH,
    LDR PC)."""
    m = mnemonic.split(".")[0]  # .w / .n
    if m in ("b", "bx", "blx"):
        return "branch", 0
    if m == "bl":
        return "bl", 0
    if m in ("cbz", "cbnz") or (m[:1] == "b" and m[1:] in CONDITIONS):
        return "cond", 0
    if m[:2] == "it" and set(m[2:]) <= {"t", "e"}:
        return "alu", 0
    if len(m) > 2 and m[-2:] in CONDITIONS and m[:-2] in ARM_KNOWN:
        m = m[:-2]  # executed in an IT block: the cost of the instruction
    pc_list = re.search(r"\{[^}]*\bpc\b", operands) is not None
    if m in ("push", "pop") or m.startswith("ldm") or m.startswith("stm"):
        return ("multi_pc" if pc_list else "multi"), register_count(operands)
    dest = operands.split(",")[0].strip()
    if m in ("tbb", "tbh") or (m == "ldr" and dest == "pc"):
        return "table", 0
    if m in ("mov", "add") and dest == "pc":
        return "branch", 0
    if m in ("ldrd", "strd"):
        return "dual", 0
    if m.startswith("ldr"):
        return "load", 0
    if m.startswith("str"):
        return "store", 0
    if m in ("mul", "muls"):
        return "mul", 0
    if m in ("mla", "mls"):
        return "mla", 0
    if m in ("umull", "smull"):
        return "mull", 0
    if m in ("umlal", "smlal"):
        return "mlal", 0
    if m in ("sdiv", "udiv"):
        return "div", 0
    if m in ("mrs", "msr"):
        return "sysreg", 0
    if m in ("bkpt", "svc", "wfi", "wfe", "nop", "dmb", "dsb", "isb", "cpsie", "cpsid"):
        return "misc", 0
    return "alu", 0


def arm_cycles(core, kind, n, taken, after_memory):
    """Cycles of one Arm instruction (taken: for "cond", whether the branch was taken)."""
    t = ARM_TABLES[core]
    m0 = core == "M0"
    if kind == "branch":
        return 3 if m0 else 1 + REFILL
    if kind == "bl":
        return 4 if m0 else 1 + REFILL
    if kind == "cond":
        return (3 if m0 else 1 + REFILL) if taken else 1
    if kind == "multi":
        return 1 + n
    if kind == "multi_pc":
        return 4 + n if m0 else 1 + n + REFILL
    if kind == "table":
        return 2 + REFILL
    if kind == "load" and after_memory and not m0:
        return 1  # pipelined behind the previous load/store
    return t[kind]


def rv_class(mnemonic, operands):
    m = mnemonic
    if m in RV_BRANCHES:
        return "cond"
    if m in RV_JUMPS:
        return "jump"
    if m in RV_LOADS:
        return "load"
    if m in RV_STORES:
        return "store"
    if m in ("mulh", "mulhu", "mulhsu"):
        return "mulh"
    if m in ("div", "divu", "rem", "remu"):
        return "div"
    if m == "mul":
        return "mul"
    if m.startswith("csrr") and re.search(r"\b(minstret|mcycle|cycle|instret)", operands):
        return "counter"
    return "alu"


RV_TABLE = {"alu": 1, "mul": 1, "mulh": 5, "div": 19, "load": 1, "store": 1, "jump": 2,
            "counter": 4}


def block_cost(isa, core, insns):
    """Cost of one translated block: (cycles when its last instruction is not a taken
    conditional branch, extra cycles when it is, instructions by class, whether its last
    instruction is a conditional branch, its fall-through address).
    insns: [(address, size, mnemonic, operands)]."""
    cycles = 0
    extra_if_taken = 0
    classes = {}
    after_memory = False
    for i, (address, size, mnemonic, operands) in enumerate(insns):
        if isa == "arm":
            kind, n = arm_class(mnemonic, operands)
            c = arm_cycles(core, kind, n, False, after_memory)
            if kind == "cond":
                extra_if_taken += arm_cycles(core, kind, n, True, after_memory) - c
            after_memory = kind in ("load", "store")
        else:
            kind = rv_class(mnemonic, operands)
            if kind == "cond":
                c = 1
                extra_if_taken += 2
            else:
                c = RV_TABLE[kind]
            if kind == "load" and i + 1 < len(insns):
                dest = operands.split(",")[0].strip()
                following = re.split(r"[,()\s]+", insns[i + 1][3])
                if dest in following[1:] or (insns[i + 1][2] in RV_STORES | RV_BRANCHES
                                             and dest in following):
                    c += 1  # load-use hazard
        classes[kind] = classes.get(kind, 0) + 1
        cycles += c
    last = insns[-1] if insns else (0, 0, "", "")
    is_cond = (arm_class(last[2], last[3])[0] if isa == "arm" else rv_class(last[2], last[3])) \
        == "cond"
    return cycles, extra_if_taken, classes, is_cond, last[0] + last[1]


def self_test():
    """boards.cycle_model: the parser and the tables on in_asm lines as QEMU prints them."""
    arm = [parse_in_asm(l) for l in (
        "0x00000040:  4811       ldr      r0, [pc, #0x44]",
        "0x00000042:  4b12       ldr      r3, [pc, #0x48]",
        "0x00000044:  b510       push     {r4, lr}",
        "0x00000046:  4298       cmp      r0, r3",
        "0x00000048:  d20b       bhs      #0x62")]
    assert arm[0] == (0x40, 2, "ldr", "r0, [pc, #0x44]"), arm[0]
    # M0: LDR 2 + LDR 2 + PUSH 1+2 + CMP 1 + B<c> not taken 1; taken 3.
    m0 = block_cost("arm", "M0", arm)
    assert m0[:2] == (9, 2) and m0[3] and m0[4] == 0x4a, m0
    # M4: the second LDR pipelines behind the first (1); B<c> taken 1+P.
    assert block_cost("arm", "M4", arm)[:2] == (8, 2)
    bl = parse_in_asm("0x0000007e:  f007 f83b  bl       #0x70f8")
    assert bl == (0x7e, 4, "bl", "#0x70f8"), bl
    assert block_cost("arm", "M0", [bl])[0] == 4 and block_cost("arm", "M4", [bl])[0] == 3
    pop = parse_in_asm("0x00000518:  bdf0       pop      {r4, r5, r6, r7, pc}")
    assert block_cost("arm", "M0", [pop])[0] == 9 and block_cost("arm", "M4", [pop])[0] == 8
    assert arm_class("umlal", "r0, r1, r2, r3") == ("mlal", 0)
    assert arm_class("movge.w", "r0, #1") == ("alu", 0)
    assert arm_class("udivls", "r0, r1, r2") == ("div", 0)
    assert arm_class("teq.w", "r0, r1") == ("alu", 0)
    assert arm_class("ldm.w", "sp!, {r4, r5, pc}") == ("multi_pc", 3)
    assert block_cost("arm", "M3", [parse_in_asm("0x10:  fba0 0102  umull    r0, r1, r0, r2")])[0] == 4
    rv = [parse_in_asm(l) for l in (
        "0x80000462:  0a05a783          lw                      a5,160(a1)",
        "0x80000466:  00b78533          add                     a0,a5,a1",
        "0x8000046a:  fe051ce3          bnez                    a0,-8                  # 0x80000462")]
    assert rv[0] == (0x80000462, 4, "lw", "a5,160(a1)"), rv[0]
    # LW 1 + load-use 1, ADD 1, BNEZ not taken 1 (taken 3).
    cost = block_cost("rv", "RV", rv)
    assert cost[:2] == (4, 2) and cost[3] and cost[4] == 0x8000046e, cost
    ret = parse_in_asm("0x800004aa:  8082              ret                     ")
    assert ret == (0x800004aa, 2, "ret", "") and block_cost("rv", "RV", [ret])[0] == 2
    print("cycle_model: self test passed")


if __name__ == "__main__":
    self_test()
