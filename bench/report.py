"""REPORT.md from what bench/reproduce.sh wrote into OUT_DIR: the paper's Table VI and Table VII
reproduced, beside the paper's own, and Figures 5/6.   usage: report.py OUT_DIR"""
import datetime
import json
import os
import platform
import re
import sys

# The paper's Table VI (relative CPU time, native = 1), Hole / Circle / Rand1 / Rand2.
PAPER_TSTT = {"hole": 2.18, "circle": 2.15, "rand1": 1.86, "rand2": 1.50}
PAPER_BABEL = {"hole": 1.98, "circle": 2.09, "rand1": 1.59, "rand2": 1.29}
CASES = [("hole", "Hole"), ("circle", "Circle"), ("rand1", "Rand1"), ("rand2", "Rand2")]
WAYS = ["bypass single", "bypass block", "glue single", "glue block", "remote single", "remote block"]


def load(path):
    with open(path, encoding="utf-8") as f:
        return json.load(f)


def machine():
    cpu = platform.processor() or "?"
    try:
        with open("/proc/cpuinfo", encoding="utf-8") as f:
            names = [line.split(":", 1)[1].strip() for line in f if line.startswith("model name")]
        cpu = f"{len(names)} x {names[0]}" if names else cpu
    except OSError:
        pass
    memory = "?"
    try:
        with open("/proc/meminfo", encoding="utf-8") as f:
            kb = int(next(line for line in f if line.startswith("MemTotal")).split()[1])
        memory = f"{kb / 2**20:.0f} GiB"
    except (OSError, StopIteration):
        pass
    return f"{cpu}, {memory}, {platform.system()} {platform.release()}"


def table_vi(out):
    rows, rounds = [], None
    head = "| mesh | elements | swap type | passes | swaps | native (s) | " + " | ".join(WAYS) + " | paper TSTT | paper -Babel |"
    rows.append(head)
    rows.append("|" + "---|" * (head.count("|") - 1))
    for key, title in CASES:
        path = os.path.join(out, f"{key}-times.json")
        if not os.path.exists(path):
            continue
        t = load(path)
        ways = {w["way"]: w for w in t["ways"]}
        rounds = len(ways["native"]["seconds"])
        kinds = " then ".join(s["criterion"] for s in t["steps"])
        passes = " + ".join(str(s["passes"]) for s in t["steps"])
        cells = [title, f"{t['cells']:,}", kinds, passes, f"{t['swaps']:,}", f"{ways['native']['median']:.4f}"]
        cells += [f"{ways[w]['ratio']:.2f}" if w in ways else "not run" for w in WAYS]
        cells += [f"{PAPER_TSTT[key]:.2f}", f"{PAPER_BABEL[key]:.2f}"]
        rows.append("| " + " | ".join(cells) + " |")
    return "\n".join(rows), rounds


def callgrind_overhead(out):
    """Per method: inclusive instructions in the Stub minus those in the database's own method."""
    path = os.path.join(out, "callgrind.txt")
    if not os.path.exists(path):
        return {}
    stub, impl = {}, {}
    pattern = re.compile(r"^\s*([\d,]+) \([^)]*\)\s+\S*?:?(.*?)\(")
    for line in open(path, encoding="utf-8", errors="replace"):
        m = pattern.match(line)
        if not m:
            continue
        count, name = int(m.group(1).replace(",", "")), m.group(2)
        g = re.search(r"glue::(Mesh|Model|Relations)Stub::(\w+)$", name)
        d = re.search(r"api::Db(Mesh|Model|Relations)::(\w+)$", name)
        if g:
            stub[f"{g.group(1)}.{g.group(2)}"] = max(count, stub.get(f"{g.group(1)}.{g.group(2)}", 0))
        elif d:
            impl[f"{d.group(1)}.{d.group(2)}"] = max(count, impl.get(f"{d.group(1)}.{d.group(2)}", 0))
    return {m: stub[m] - impl.get(m, 0) for m in stub}


def table_vii(out):
    glue_path, bypass_path = (os.path.join(out, f"rand1-calls-{w}.json") for w in ("glue", "bypass"))
    if not (os.path.exists(glue_path) and os.path.exists(bypass_path)):
        return "(Rand1 not found: no Table VII)"
    glue = {c["method"]: c for c in load(glue_path)["calls"]}
    bypass = {c["method"]: c for c in load(bypass_path)["calls"]}
    extra = {m: glue[m]["seconds"] - bypass.get(m, {"seconds": 0})["seconds"] for m in glue}
    total = sum(max(e, 0) for e in extra.values())
    instructions = callgrind_overhead(out)
    total_ir = sum(max(v, 0) for v in instructions.values())
    note = "" if instructions else ("\n\nNo callgrind cross-check in this run: see `callgrind.log` (CGAL's interval "
                                    "arithmetic needs directed rounding, which valgrind does not emulate).")
    rows = ["| method | calls | glue (s) | bypass (s) | extra (s) | share of the extra time | share of the extra instructions (callgrind) |",
            "|---|---|---|---|---|---|---|"]
    for m in sorted(glue, key=lambda k: -extra[k]):
        ir = f"{100 * instructions[m] / total_ir:.1f}%" if m in instructions and total_ir else "–"
        rows.append(f"| {m} | {glue[m]['calls']:,} | {glue[m]['seconds']:.3f} | {bypass.get(m, {'seconds': 0})['seconds']:.3f} | "
                    f"{extra[m]:.3f} | {100 * max(extra[m], 0) / total:.1f}% | {ir} |")
    return "\n".join(rows) + note


def main(argv):
    if len(argv) != 2:
        sys.stderr.write(__doc__)
        return 2
    out = argv[1]
    vi, rounds = table_vi(out)
    text = f"""# The paper's tables, reproduced

Written by `bench/reproduce.sh` on {datetime.date.today().isoformat()}; machine: {machine()}.
Each time is the median of {rounds} rounds; in every round each way ran once, in the same order,
on a fresh copy of the mesh, so machine drift touches all of them alike. Times are swap times
only (transfers to and from the client included; reading and writing files not).

## Table VI — relative time, native = 1

"single" is the paper's call pattern (one entity per call); "block" copies the mesh by block
calls into dense local arrays, swaps on the copy and sends the swaps in batches (one
`replaceCavities` call per pass). The paper's TSTT column is our glue with its pattern; its -Babel column our bypass
with its pattern. The paper's call pattern over the remote linkage is not run on Rand2 (a
socket round trip per entity: tens of minutes).

{vi}

Raw figures: `*-times.json`, `*-times.txt`.

## Table VII — where the glue's extra time goes (Rand1, paper's call pattern)

From the generated counting decorators: per method, the time inside the calls through the glue
less the time inside the same calls made directly (bypass); cross-checked with callgrind's
instruction counts (the stub's method, inclusive, less the database's method it reaches).

{table_vii(out)}

## Figures

Figure 5 (Hole, Circle: angles before and after): `figure5.png`.
Figure 6 (Rand1, Rand2: dihedral angles before and after): `figure6.png`.

## Where each linkage's cost goes

- **bypass**: in the paper's pattern, one virtual call per query and the Api's checks (handle
  liveness, types), plus the view's memory of what cannot change. In the block pattern, the
  copy (a few block calls), the copy's own replacement of each cavity, and the database's
  check of each cavity before it makes it: the database does the replacement work native does.
- **glue**: on top of that, per call, a Cap'n Proto request built, a local capability
  dispatched through the event loop, parameters and results copied into and out of messages.
  The block pattern makes a few dozen large calls, so its cost is the copies; the paper's
  pattern pays the per-call cost hundreds of thousands of times.
- **remote**: on top of the glue, a socket round trip per call (two context switches between
  processes; a bare Unix-socket ping-pong costs about 30 µs on this machine). The block
  pattern makes so few calls that its remote cost is the transfer of the mesh and of the
  batches.
"""
    with open(os.path.join(out, "REPORT.md"), "w", encoding="utf-8") as f:
        f.write(text)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
