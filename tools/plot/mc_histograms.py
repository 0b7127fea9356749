#!/usr/bin/env python3
"""Histograms of a Monte Carlo's summary metrics, one PNG per metric.

Reads the JSON summary `cosim run` (or `cosim merge`) wrote for a scenario
with `monte_carlo:` and writes <prefix>.hist-<metric>.png for every metric
with a finite value in some run ("never", null in the JSON, is counted in
the title). A quantile check on the metric draws its bound and the measured
quantile. The PNGs carry no time stamp or version (savefig metadata), so the
same JSON gives the same bytes.
"""
import argparse
import json
import math
import os
import sys

SKIPPED = {"window_start_s", "reference_m"}  # the window, not an outcome


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--json", required=True, help="the JSON summary")
    parser.add_argument("--prefix", required=True, help="<out>/<stem>: PNGs are <prefix>.hist-<metric>.png")
    args = parser.parse_args(argv)
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    with open(args.json, encoding="utf-8") as f:
        summary = json.load(f)
    runs = summary["runs"]
    checks = summary.get("monte_carlo", {}).get("checks", [])
    names = []
    for run in runs:
        for name in run["metrics"]:
            if name not in names and name not in SKIPPED:
                names.append(name)
    written = []
    for name in names:
        values = [r["metrics"].get(name) for r in runs]
        finite = [v for v in values if v is not None and math.isfinite(v)]
        if not finite:
            continue
        never = len(values) - len(finite)
        fig, ax = plt.subplots(figsize=(6.4, 4.0))
        bins = min(50, max(5, int(math.sqrt(len(finite)) * 2)))
        ax.hist(finite, bins=bins, color="#4878a8", edgecolor="white")
        metric = name.rsplit("_", 1)[0] if name.rsplit("_", 1)[-1] in ("s", "m", "n", "deg", "percent") else name
        metric = name[: -len("_n_s")] if name.endswith("_n_s") else metric
        for check in checks:
            if not check["message"].startswith(metric + " quantile"):
                continue
            if check["measured"] is not None:
                ax.axvline(check["measured"], color="#d62728", linestyle="-", label="quantile: " + check["message"].split(":")[0])
        ax.set_xlabel(name)
        ax.set_ylabel("runs")
        title = "%s: %s over %d runs" % (summary.get("scenario", ""), name, len(values))
        if never:
            title += " (%d never)" % never
        ax.set_title(title, fontsize=9)
        handles, _ = ax.get_legend_handles_labels()
        if handles:
            ax.legend(loc="best", fontsize=7)
        fig.tight_layout()
        out = "%s.hist-%s.png" % (args.prefix, name)
        os.makedirs(os.path.dirname(os.path.abspath(out)), exist_ok=True)
        partial = out + ".partial"
        fig.savefig(partial, format="png", dpi=100, metadata={"Software": None})
        plt.close(fig)
        os.replace(partial, out)
        written.append(out)
    print("\n".join(written))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
