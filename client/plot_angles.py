"""Angle distributions before and after swapping (the paper's Figure 5), from the JSON
reports of `meshswap swap --report`.  usage: plot_angles.py OUT.png REPORT.json [REPORT.json ...]
Each report is one panel: its name is the report's file name without .json."""
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def panel(ax, name, report):
    before = report["quality_before"]["angle_bins"]
    after = report["quality_after"]["angle_bins"]
    edges = [10 * k for k in range(len(before))]
    ax.bar([e + 2.5 for e in edges], before, width=4.5, label="before", color="#c44e52")
    ax.bar([e + 7.5 for e in edges], after, width=4.5, label="after", color="#4c72b0")
    kind = "dihedral angle" if report["dim"] == 3 else "angle"
    counted = f"{report['swaps']} swaps" + (f", {report['flips']} flips" if report["dim"] == 3 else "")
    ax.set_title(f"{name}: {counted} ({', '.join(s['criterion'] for s in report['steps'])})")
    ax.set_xlabel(f"{kind} (degrees, 10-degree bins)")
    ax.set_ylabel("count")
    ax.set_xlim(0, 180)
    ax.set_xticks(range(0, 181, 20))
    ax.legend()


def main(argv):
    if len(argv) < 3:
        sys.stderr.write(__doc__)
        return 2
    out, reports = argv[1], argv[2:]
    fig, axes = plt.subplots(len(reports), 1, figsize=(8, 3.2 * len(reports)), squeeze=False)
    for ax, path in zip(axes[:, 0], reports):
        with open(path, encoding="utf-8") as f:
            panel(ax, os.path.basename(path).removesuffix(".json"), json.load(f))
    fig.tight_layout()
    tmp = out + ".tmp.png"
    fig.savefig(tmp, dpi=110)
    os.replace(tmp, out)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
