#!/usr/bin/env python3
"""Vector arithmetic per kept pair in the generated code of the pair sums (docs/benchmarks.md).

    python3 bench/kept_loop_ops.py build/CMakeFiles/kinsph_kernels.dir/kernels/pair_sums.cpp.o

For each instruction set and kernel, the fused density + gradient functions, single query
(`accumulate<Shape, true>`) and group (`accumulate_group<Shape, true>`, where the set has one), are
disassembled (objdump -d), its kept-pair loop found as the innermost
backward jump that encloses the vector division (the Wendland kernels: the square root), and the
instructions in it counted: FMA, multiply, add/subtract, square root and division on packed
doubles, then spills (loads/stores on the stack) and all instructions. One pass of the loop
handles one vector of pairs, so the lane operations per pair are the vector instructions per pass
(each vector instruction does one operation on every lane). Counted as in the issue: a FMA is
one operation, as a multiply or an add is.
"""
import re
import subprocess
import sys

SETS = {"isa_baseline": ("sse2", "xmm"), "isa_avx2": ("avx2", "ymm"), "isa_avx512": ("avx512", "zmm")}
SHAPES = ["CuspShape", "SplineShape", "WendlandShape", "WendlandC4Shape"]
CLASSES = {
    "fma": re.compile(r"^vf(n?)m(add|sub)\d+pd"),
    "mul": re.compile(r"^v?mulpd"),
    "add": re.compile(r"^v?(add|sub)pd"),
    "sqrt": re.compile(r"^v?sqrtpd"),
    "div": re.compile(r"^v?divpd"),
}


def functions(obj):
    text = subprocess.run(["objdump", "-d", "--no-show-raw-insn", "-C", obj], check=True, capture_output=True,
                          text=True).stdout
    out, name = {}, None
    for line in text.splitlines():
        m = re.match(r"^[0-9a-f]+ <(.*)>:$", line)
        if m:
            name = m.group(1)
            out[name] = []
            continue
        m = re.match(r"^\s*([0-9a-f]+):\s+(\S+)\s*(.*)$", line)
        if m and name:
            out[name].append((int(m.group(1), 16), m.group(2), m.group(3)))
    return out


def kept_loop(code, marker):
    at = [i for i, (_, op, _) in enumerate(code) if re.match(marker, op)]
    best = None
    for i, (addr, op, args) in enumerate(code):
        m = re.match(r"^([0-9a-f]+) <", args)
        if not (op.startswith("j") and m):
            continue
        target = int(m.group(1), 16)
        if target >= addr:
            continue
        start = next(k for k, (a, _, _) in enumerate(code) if a >= target)
        if any(start <= k <= i for k in at) and (best is None or i - start < best[1] - best[0]):
            best = (start, i)
    return code[best[0]:best[1] + 1] if best else []


def main(obj):
    funcs = functions(obj)
    print("| set | kernel | path | FMA | mul | add/sub | sqrt | div | vector arithmetic per vector = lane ops per pair | "
          "stack loads/stores | instructions in the loop |")
    print("|---|---|---|---:|---:|---:|---:|---:|---:|---:|---:|")
    for ns, (set_name, reg) in SETS.items():
        for shape, path in [(s, p) for s in SHAPES for p in ("accumulate", "accumulate_group")]:
            key = next((k for k in funcs if f"{ns}::{path}<kinsph::pair_sums::{ns}::{shape}, true>" in k), None)
            if key is None:
                continue
            marker = r"^v?sqrtpd" if shape.startswith("Wendland") else r"^v?divpd"
            loop = kept_loop(funcs[key], marker)
            counts = {c: sum(1 for _, op, args in loop if rx.match(op) and reg in args) for c, rx in CLASSES.items()}
            spills = sum(1 for _, op, args in loop if "(%rsp" in args)
            total = sum(counts.values())
            print(f"| {set_name} | {shape[:-5].lower()} | {'group' if path.endswith('group') else 'single'} | {counts['fma']} | {counts['mul']} | {counts['add']} | "
                  f"{counts['sqrt']} | {counts['div']} | {total} | {spills} | {len(loop)} |")


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "build/CMakeFiles/kinsph_kernels.dir/kernels/pair_sums.cpp.o")
