"""Plots of a `tenon bench` results file (JSON lines), with matplotlib:

    python3 -m tenon.plots results.jsonl [-o PREFIX]

writes PREFIX.time.svg/.png (plan time against size, one line per family,
the median and the runs), PREFIX.success.svg/.png (the share of runs
planned against size) and PREFIX.conflicts.svg/.png (conflicts recorded by
the search against size). PREFIX defaults to the results file without its
extension. Plots carry no date, so the SVGs differ only where the timings do.
"""

import argparse
import json
import pathlib
import statistics
import sys
from collections import defaultdict


def read(path):
    with open(path) as f:
        return [json.loads(line) for line in f if line.strip()]


def draw(lines, prefix):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    matplotlib.rcParams["svg.hashsalt"] = "tenon"  # stable ids in the SVG

    by_family = defaultdict(lambda: defaultdict(list))
    for line in lines:
        by_family[line.get("family", "?")][line.get("size", 0)].append(line)
    written = []

    def save(fig, name):
        for ext in ("svg", "png"):
            path = f"{prefix}.{name}.{ext}"
            fig.savefig(path, metadata={"Date": None} if ext == "svg" else None)
            written.append(path)
        plt.close(fig)

    fig, ax = plt.subplots(figsize=(6, 4))
    for family, sizes in sorted(by_family.items()):
        xs = sorted(sizes)
        times = [[r["time_ms"]["plan"] for r in sizes[x] if "plan" in r.get("time_ms", {})] for x in xs]
        ax.plot(xs, [statistics.median(t) if t else float("nan") for t in times], marker="o", label=family)
        for x, t in zip(xs, times):
            ax.scatter([x] * len(t), t, s=6, alpha=0.3)
    ax.set_xlabel("size (moving parts)")
    ax.set_ylabel("plan time (ms)")
    ax.set_yscale("log")
    ax.set_title("time against size")
    ax.legend(fontsize=7)
    save(fig, "time")

    fig, ax = plt.subplots(figsize=(6, 4))
    for family, sizes in sorted(by_family.items()):
        xs = sorted(sizes)
        ax.plot(xs, [sum(r.get("status") == "planned" for r in sizes[x]) / len(sizes[x]) for x in xs],
                marker="o", label=family)
    ax.set_xlabel("size (moving parts)")
    ax.set_ylabel("share planned")
    ax.set_ylim(-0.05, 1.05)
    ax.set_title("success rate")
    ax.legend(fontsize=7)
    save(fig, "success")

    fig, ax = plt.subplots(figsize=(6, 4))
    for family, sizes in sorted(by_family.items()):
        xs = sorted(sizes)
        ax.plot(xs, [statistics.mean(r.get("conflicts", 0) for r in sizes[x]) for x in xs], marker="o", label=family)
    ax.set_xlabel("size (moving parts)")
    ax.set_ylabel("conflicts (mean)")
    ax.set_title("conflicts")
    ax.legend(fontsize=7)
    save(fig, "conflicts")
    return written


def main(argv=None):
    parser = argparse.ArgumentParser(prog="python3 -m tenon.plots", description=__doc__.split("\n")[0])
    parser.add_argument("results")
    parser.add_argument("-o", "--prefix")
    args = parser.parse_args(argv)
    try:
        lines = read(args.results)
    except (OSError, ValueError) as e:
        print(f"error: {args.results}: {e}", file=sys.stderr)
        return 2
    prefix = args.prefix or str(pathlib.Path(args.results).with_suffix(""))
    for path in draw(lines, prefix):
        print(f"wrote {path}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
