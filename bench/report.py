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


def table_vi_cpu(out):
    """The in-process ways' CPU time (every thread of the process), native's = 1."""
    in_process = [w for w in WAYS if not w.startswith("remote")]
    head = "| mesh | native CPU (s) | " + " | ".join(in_process) + " |"
    rows = [head, "|" + "---|" * (head.count("|") - 1)]
    for key, title in CASES:
        path = os.path.join(out, f"{key}-times.json")
        if not os.path.exists(path):
            continue
        ways = {w["way"]: w for w in load(path)["ways"]}
        if "cpu_ratio" not in ways["native"]:
            continue
        cells = [title, f"{ways['native']['cpu_median']:.4f}"]
        cells += [f"{ways[w]['cpu_ratio']:.2f}" if w in ways else "not run" for w in in_process]
        rows.append("| " + " | ".join(cells) + " |")
    return "\n".join(rows)


# One function of `callgrind_annotate --inclusive=yes`: "1,234 (5.6%)  FILE:FUNCTION [OBJECT]".
ANNOTATE_LINE = re.compile(r"^\s*([\d,]+) \([^)]*\)\s+[^:\s]*:(.+?)(?: \[[^\]]*\])?$")
ANNOTATE_TOTAL = re.compile(r"^\s*([\d,]+) \([^)]*\)\s+PROGRAM TOTALS$")
# The function itself (anchored: not a template of it such as call_remote<...Stub::m...>).
STUB = re.compile(r"^(?:\w+::)*glue::(Mesh|Model|Relations)Stub::(\w+)\(")
DB = re.compile(r"^(?:\w+::)*api::Db(Mesh|Model|Relations)::(\w+)\(")


def annotated(out, linkage):
    """Inclusive instructions per function of callgrind-LINKAGE.txt, and the run's total."""
    path = os.path.join(out, f"callgrind-{linkage}.txt")
    if not os.path.exists(path):
        return None, None
    functions, total = {}, None
    with open(path, encoding="utf-8", errors="replace") as f:
        for line in f:
            if t := ANNOTATE_TOTAL.match(line):
                total = int(t.group(1).replace(",", ""))
            elif m := ANNOTATE_LINE.match(line):
                # With -g, the code a function inlined from a header is listed as HEADER:FUNCTION,
                # with part of its cost; the entry its callers reach holds it all: keep the largest.
                count, name = int(m.group(1).replace(",", "")), m.group(2)
                functions[name] = max(count, functions.get(name, 0))
    return functions, total


def per_method(functions, pattern):
    """Interface.method -> inclusive instructions of the functions PATTERN names."""
    found = {}
    for name, count in functions.items():
        m = pattern.match(name)
        if m:
            key = f"{m.group(1)}.{m.group(2)}"
            found[key] = max(count, found.get(key, 0))
    return found


def callgrind_overhead(out):
    """The glue's extra instructions, from the two callgrind runs (the swap only): per method, the
    stub's method (inclusive) less the database's method it reaches, in the glue run; and in all,
    the glue run less the bypass run. None when the cross-check did not run."""
    glue, glue_total = annotated(out, "glue")
    _, bypass_total = annotated(out, "bypass")
    if not glue or glue_total is None or bypass_total is None:
        return None
    stub, impl = per_method(glue, STUB), per_method(glue, DB)
    methods = {m: stub[m] - impl.get(m, 0) for m in stub}
    return {"methods": methods, "glue": glue_total, "bypass": bypass_total, "extra": glue_total - bypass_total}


def no_callgrind_note(out):
    path = os.path.join(out, "callgrind-skipped.txt")
    why = open(path, encoding="utf-8").read().strip() if os.path.exists(path) else "its output is missing"
    return (f"\n\nNo callgrind cross-check in this run: {why}. (It needs valgrind and the build of preset "
            "`callgrind`, whose CGAL does not rely on directed rounding, which valgrind does not emulate.)")


def swaps(out, name):
    path = os.path.join(out, f"{name}.json")
    return load(path)["swaps"] if os.path.exists(path) else None


def ratio_line(out, glue, bypass, ir):
    """Below Table VII: the whole swap, glue against bypass, in instructions and in time."""
    parts = []
    if ir:
        parts.append(f"instructions (callgrind, the swap only): glue {ir['glue']:,}, bypass {ir['bypass']:,}, "
                     f"ratio {ir['glue'] / ir['bypass']:.2f}")
    parts.append(f"time (the counting runs' swap time): glue {glue['swap_seconds']:.3f} s, "
                 f"bypass {bypass['swap_seconds']:.3f} s, ratio {glue['swap_seconds'] / bypass['swap_seconds']:.2f}")
    times = os.path.join(out, "rand1-times.json")
    if os.path.exists(times):
        ways = {w["way"]: w for w in load(times)["ways"]}
        if "glue single" in ways and "bypass single" in ways:
            parts.append(f"time uncounted (Table VI): ratio {ways['glue single']['median'] / ways['bypass single']['median']:.2f}")
    line = "Glue against bypass, the whole swap: " + "; ".join(parts) + "."
    if ir:
        made = {w: swaps(out, f"rand1-callgrind-{w}") for w in ("glue", "bypass")}
        if made["glue"] == made["bypass"] == glue["swaps"]:
            line += f" The callgrind runs made the same {glue['swaps']:,} swaps as the counting runs."
        else:
            line += (f" The callgrind runs made {made['glue']} (glue) and {made['bypass']} (bypass) swaps, the counting "
                     f"runs {glue['swaps']:,}: under valgrind some predicates were decided otherwise, so the instructions "
                     "are those of another swap.")
    return line


def table_vii(out):
    glue_path, bypass_path = (os.path.join(out, f"rand1-calls-{w}.json") for w in ("glue", "bypass"))
    if not (os.path.exists(glue_path) and os.path.exists(bypass_path)):
        return "(Rand1 not found: no Table VII)"
    glue_run, bypass_run = load(glue_path), load(bypass_path)
    glue = {c["method"]: c for c in glue_run["calls"]}
    bypass = {c["method"]: c for c in bypass_run["calls"]}
    extra = {m: glue[m]["seconds"] - bypass.get(m, {"seconds": 0})["seconds"] for m in glue}
    total = sum(max(e, 0) for e in extra.values())
    ir = callgrind_overhead(out)

    def share(instructions):
        return f"{100 * instructions / ir['extra']:.1f}%" if ir and ir["extra"] else "–"

    rows = ["| method | calls | glue (s) | bypass (s) | extra (s) | share of the extra time | share of the extra instructions (callgrind) |",
            "|---|---|---|---|---|---|---|"]
    for m in sorted(glue, key=lambda k: -extra[k]):
        cell = share(ir["methods"][m]) if ir and m in ir["methods"] else "–"
        rows.append(f"| {m} | {glue[m]['calls']:,} | {glue[m]['seconds']:.3f} | {bypass.get(m, {'seconds': 0})['seconds']:.3f} | "
                    f"{extra[m]:.3f} | {100 * max(extra[m], 0) / total:.1f}% | {cell} |")
    if ir:
        outside = ir["extra"] - sum(v for m, v in ir["methods"].items() if m in glue)
        rows.append(f"| outside these methods' stubs | | | | | | {share(outside)} |")
    note = "" if ir else no_callgrind_note(out)
    return "\n".join(rows) + note + "\n\n" + ratio_line(out, glue_run, bypass_run, ir)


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
calls into dense local arrays, swaps on the copy and sends the swaps in batches of up to ~650
3D cavities (the first of each pass ~40, each next twice as long) on a cavity stream
(`streamCavities`, unanswered: the database applies the batches while the client computes the
next ones, in process on a thread of its own with up to 8 queued, over a socket in the server;
the handles made are collected once per 3D pass, and once at the end of a 2D swap, whose later
passes take their edges from the pass before). The paper's TSTT column is our glue with its
pattern; its -Babel column our bypass with its pattern. The paper's call pattern over the
remote linkage is not run on Rand2 (a socket round trip per entity: tens of minutes).

{vi}

In process, the database applies each batch of the block pattern on a thread of its own while
the swap goes on (as the server does over a socket), so the block pattern's time above is the
swap's thread's; the CPU time of both threads together, native = 1:

{table_vi_cpu(out)}

Every way runs in one process here, round after round, and that process keeps the memory it
frees (`use_huge_page_heap`, as `meshswap` and `meshswap-server` do): so from the second round
on each way finds its memory already mapped. On a virtual machine a fresh 4 KiB page can cost
~9 us to fault; a single `meshswap swap` still pays that for the block pattern's copy of the
mesh, which native does not make. `MESHSWAP_MALLOC_DEFAULTS=1 bench/reproduce.sh ...` measures
with malloc's defaults instead.

Raw figures: `*-times.json`, `*-times.txt`.

## Table VII — where the glue's extra time goes (Rand1, paper's call pattern)

From the generated counting decorators: per method, the time inside the calls through the glue
less the time inside the same calls made directly (bypass); its share is of the sum of those.
Cross-checked with callgrind's instruction counts, on the same swap without the decorators,
counted inside the swap only: per method, the stub's method (inclusive) less the database's
method it reaches; its share is of all the extra instructions of the glue (the glue run's less
the bypass run's), the rest being spent outside the stubs. Valgrind rounds to nearest, so the
callgrind runs use a build of their own (preset `callgrind`). In it, CGAL widens its intervals
in software instead of relying on directed rounding: its predicates stay right under valgrind
but cost more, so it serves to count instructions, not to time or to make meshes.

{table_vii(out)}

## Figures

Figure 5 (Hole, Circle: angles before and after): `figure5.png`.
Figure 6 (Rand1, Rand2: dihedral angles before and after): `figure6.png`.

## Where each linkage's cost goes

- **bypass**: in the paper's pattern, one virtual call per query and the Api's checks (handle
  liveness, types), plus the view's memory of what cannot change. In the block pattern, the
  copy (a few block calls, their handles turned into the copy's numbers, by a table over the
  handles' range while they fill one), the copy's own replacement of each cavity, and the
  database's check of each cavity before it makes it (for a plain 2D edge flip, its shape and
  two orientations): the database does the replacement work native does.
  The database's check and replacement run on its own thread, beside the swap (that thread
  starts on another CPU than the swap's), so they cost time only where the swap waits for
  them (the batches still queued when a 3D pass ends or the swap ends, and in 2D, where a
  swap is cheap, whenever the database falls 8 batches behind; a 2D swap sends its queue as a
  pass ends, and its next pass runs while the database finishes); they cost CPU time all
  the same. The copy is memory native does not need: fresh pages, unless the
  process has freed as much before.
- **glue**: on top of that, per call, a Cap'n Proto request built, a local capability
  dispatched through the event loop, parameters and results copied into and out of messages.
  The block pattern makes a few dozen large calls, so its cost is the copies; the paper's
  pattern pays the per-call cost hundreds of thousands of times.
- **remote**: on top of the glue, a socket round trip per call (two context switches between
  processes; a bare Unix-socket ping-pong costs about 30 µs on this machine). The block
  pattern makes so few calls that its remote cost is the transfer of the mesh and of the
  batches, and its batches go unanswered: the server checks and applies one while the client
  swaps on, on the other core, as in process. Its time is the client's wall clock, like every
  figure here; `*-times.txt` gives the remote runs' whole wall and CPU time.
"""
    with open(os.path.join(out, "REPORT.md"), "w", encoding="utf-8") as f:
        f.write(text)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
