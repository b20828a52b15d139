#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
"""Post-build report of the SAMC21 firmware ELF: flash and RAM (arm-none-eabi-size), a check that no heap or
exception-runtime symbol is linked, and the worst-case stack depth from GCC's -fcallgraph-info=su call graphs
(.ci files: each function's own frame and its direct callees; indirect calls are charged with the largest board
callback; recursion is reported). Fails when a forbidden symbol is linked or the stack exceeds the reserved block."""
import argparse
import os
import re
import subprocess
import sys

# The forbidden symbols are the target tier's list (tests/target/check_archive.sh), plus the heap's system call.
def forbidden_pattern(path):
    text = open(path, encoding="utf-8").read()
    m = re.search(r"^forbidden='\^\((.*)\)\$'$", text, re.M)
    if not m:
        raise SystemExit(f"report: no forbidden-symbol list in {path}")
    return re.compile(r"^(" + m.group(1) + r"|_sbrk)$")


ENTRIES = ["firmwareMain", "Reset_Handler", "TC2_Handler", "SERCOM1_Handler", "Default_Handler"]
# Functions reached through the BoardIo / I2cBus / BoardClock function pointers.
CALLBACK = re.compile(r"(i2cWrite|i2cWriteRead|clockMicros|clockDelay|uartWrite|triggerLevel)")


def parse_ci(root):
    frames, edges = {}, {}
    node_re = re.compile(r'node:\s*\{\s*title:\s*"([^"]+)"\s*label:\s*"([^"]*)"')
    edge_re = re.compile(r'edge:\s*\{\s*sourcename:\s*"([^"]+)"\s*targetname:\s*"([^"]+)"')
    for dirpath, _, files in os.walk(root):
        for f in files:
            if not f.endswith(".ci"):
                continue
            text = open(os.path.join(dirpath, f), encoding="utf-8", errors="replace").read()
            for title, label in node_re.findall(text):
                m = re.search(r"(\d+) bytes \((static|dynamic|dynamic,bounded)\)", label)
                if m:
                    frames[title] = max(frames.get(title) or 0, int(m.group(1)))
                else:
                    frames.setdefault(title, None)
            for src, dst in edge_re.findall(text):
                edges.setdefault(src, set()).add(dst)
    return frames, edges


def worst(name, frames, edges, memo, stack, notes):
    if name in memo:
        return memo[name]
    if name in stack:
        notes.add("recursion through " + name)
        return 0
    own = frames.get(name)
    if own is None:
        if name != "__indirect_call":
            notes.add("no frame size for " + name + " (library or external: counted as 0)")
        own = 0
    stack.add(name)
    deepest, via = 0, []
    targets = set(edges.get(name, ()))
    if "__indirect_call" in targets:
        targets.discard("__indirect_call")
        targets |= {f for f in frames if CALLBACK.search(f)}
    for callee in targets:
        depth, path = worst(callee, frames, edges, memo, stack, notes)
        if depth > deepest:
            deepest, via = depth, path
    stack.discard(name)
    memo[name] = (own + deepest, [name] + via)
    return memo[name]


def pretty(names, cxxfilt):
    """Demangled names without the file prefix GCC gives file-local functions."""
    bare = [n.rsplit(":", 1)[-1] for n in names]
    if not cxxfilt:
        return bare
    try:
        out = subprocess.run([cxxfilt], input="\n".join(bare), check=True, capture_output=True, text=True).stdout
        lines = [line.replace("(anonymous namespace)::", "").replace("rimu::", "") for line in out.splitlines()]
        return [re.sub(r"\(.*\)( const)?$", "", line) for line in lines]
    except (OSError, subprocess.CalledProcessError):
        return bare


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--elf", required=True)
    ap.add_argument("--size", required=True)
    ap.add_argument("--nm", required=True)
    ap.add_argument("--objects", required=True)
    ap.add_argument("--flash", type=int, required=True)
    ap.add_argument("--ram", type=int, required=True)
    ap.add_argument("--stack-reserved", type=int, required=True)
    ap.add_argument("--report")
    ap.add_argument("--cxxfilt", default="")
    ap.add_argument("--forbidden-from", required=True)
    a = ap.parse_args()
    lines = []
    out = subprocess.run([a.size, "-B", a.elf], check=True, capture_output=True, text=True).stdout.splitlines()
    text, data, bss = (int(x) for x in out[1].split()[:3])
    flash, ram = text + data, data + bss
    lines.append(f"{os.path.basename(a.elf)}: flash {flash} B of {a.flash} ({100.0 * flash / a.flash:.1f} %), "
                 f"RAM {ram} B of {a.ram} ({100.0 * ram / a.ram:.1f} %; includes the {a.stack_reserved} B stack "
                 f"block); text {text}, data {data}, bss {bss}")
    syms = subprocess.run([a.nm, a.elf], check=True, capture_output=True, text=True).stdout.split("\n")
    forbidden = forbidden_pattern(a.forbidden_from)
    bad = sorted({s.split()[-1] for s in syms if s.strip() and forbidden.match(s.split()[-1])})
    if bad:
        lines.append("FORBIDDEN symbols linked: " + " ".join(bad))
    else:
        lines.append("heap/exception check: none of the heap, exception-runtime or RTTI symbols is linked")
    frames, edges = parse_ci(a.objects)
    ok = not bad
    if not frames:
        lines.append("stack: no call-graph files found")
    else:
        memo, notes = {}, set()
        for entry in ENTRIES:
            if entry in frames:
                depth, path = worst(entry, frames, edges, memo, set(), notes)
                lines.append(f"stack worst case from {entry}: {depth} B via {' > '.join(pretty(path, a.cxxfilt))}")
        main_depth = memo.get("firmwareMain", (0, []))[0]
        isr_depth = max(memo.get(h, (0, []))[0] for h in ("TC2_Handler", "SERCOM1_Handler"))
        total = main_depth + isr_depth + 32  # one interrupt on top of main, plus its hardware frame
        lines.append(f"stack estimate: firmwareMain {main_depth} B + deepest interrupt {isr_depth} B + 32 B exception frame "
                     f"= {total} B of the {a.stack_reserved} B reserved (library routines such as soft-float "
                     "helpers are not in the call graphs and count as 0)")
        largest = sorted(((frames[k], k) for k in memo if frames.get(k)), reverse=True)[:8]
        names = pretty([k for _, k in largest], a.cxxfilt)
        lines.append("largest frames reachable: " + ", ".join(f"{n} {v} B" for (v, _), n in zip(largest, names)))
        if total > a.stack_reserved:
            lines.append("STACK exceeds the reserved block")
            ok = False
    report = "\n".join(lines)
    print(report)
    if a.report:
        with open(a.report, "w", encoding="utf-8") as f:
            f.write(report + "\n")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
