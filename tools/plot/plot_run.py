#!/usr/bin/env python3
"""Figures in the style of the paper from `cosim run` CSV recordings.

One PNG with three panels sharing the time axis: pendulum angle (deg), cart
position (cm) with its reference where the recording has one (the model
controller's `setpoint_m` column), and the force on the cart (N). Several
CSVs (a sweep's runs, or PID beside LQR) are overlaid, one colour each. A run
whose pendulum fell is drawn to 1 s after the fall, which is marked.

    plot_run.py --out fig.png [--title T] [--label L]... [--mark S --mark-label M] run1.csv [run2.csv ...]

`--mark S` draws a vertical line at S seconds on every panel, labelled M
(`cosim compare`: where run B first parts from run A beyond a tolerance).

The PNG carries no time stamp or version (savefig metadata), so the same CSVs
give the same bytes. It is written to a temporary name and renamed.
Exit codes: 0 written, 2 bad input, 3 matplotlib is not installed.
"""
import argparse
import csv
import os
import sys


def read_columns(path):
    with open(path, newline="") as f:
        reader = csv.reader(f)
        try:
            header = next(reader)
        except StopIteration:
            raise ValueError(f"{path}: empty file")
        columns = {name: [] for name in header}
        for row in reader:
            for name, value in zip(header, row):
                columns[name].append(float(value))
    for needed in ("time_s", "theta_deg", "cart_position_m", "force_n"):
        if needed not in columns:
            raise ValueError(f"{path}: no column {needed} (not a cosim recording?)")
    return columns


# A fallen pendulum's run goes on (the cart runs off at full force), which
# would squash the interesting part; the figure ends this long after the fall.
AFTER_FALL_S = 1.0
FALL_DEG = 90.0


def cut_after_fall(run):
    """The run up to AFTER_FALL_S past the first time |theta| reaches 90 deg
    after having been below it, and that time (None if it never fell)."""
    t, theta = run["time_s"], run["theta_deg"]
    was_up = False
    for i, angle in enumerate(theta):
        if abs(angle) < FALL_DEG:
            was_up = True
        elif was_up:
            end = t[i] + AFTER_FALL_S
            n = next((k for k in range(i, len(t)) if t[k] > end), len(t))
            return {name: values[:n] for name, values in run.items()}, t[i]
    return run, None


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", required=True, help="PNG to write")
    parser.add_argument("--title", default="")
    parser.add_argument("--label", action="append", default=[], help="legend entry per CSV, in order")
    parser.add_argument("--mark", type=float, default=None, help="time (s) to mark on every panel")
    parser.add_argument("--mark-label", default="")
    parser.add_argument("csv", nargs="+")
    args = parser.parse_args(argv)

    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("plot_run.py: needs matplotlib (Debian: apt-get install python3-matplotlib)", file=sys.stderr)
        return 3

    try:
        runs = [read_columns(p) for p in args.csv]
    except (OSError, ValueError) as e:
        print(f"plot_run.py: {e}", file=sys.stderr)
        return 2

    labels = args.label + [""] * (len(runs) - len(args.label))
    for i, (path, label) in enumerate(zip(args.csv, labels)):
        if not label and len(runs) > 1:
            labels[i] = os.path.splitext(os.path.basename(path))[0]

    plt.rcParams.update({"font.size": 9, "axes.grid": True, "grid.alpha": 0.3, "svg.hashsalt": "cosim"})
    fig, (ax_angle, ax_pos, ax_force) = plt.subplots(3, 1, figsize=(7.0, 7.5), sharex=True)
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    for i, (run, label) in enumerate(zip(runs, labels)):
        colour = colours[i % len(colours)]
        run, fell_s = cut_after_fall(run)
        t = run["time_s"]
        if fell_s is not None:
            ax_angle.axvline(fell_s, color=colour, linewidth=0.8, linestyle=":")
            ax_angle.annotate(f"fell at {fell_s:.2f} s", xy=(fell_s, 0.0), xytext=(4, 4),
                              textcoords="offset points", color=colour, fontsize=7)
        ax_angle.plot(t, run["theta_deg"], color=colour, linewidth=1.0, label=label or None)
        ax_pos.plot(t, [x * 100.0 for x in run["cart_position_m"]], color=colour, linewidth=1.0,
                    label=label or None)
        if "setpoint_m" in run:
            # One legend entry for the dashed references, however many runs.
            ax_pos.plot(t, [x * 100.0 for x in run["setpoint_m"]], color=colour, linewidth=0.8,
                        linestyle="--", label=("reference (dashed)" if i == 0 else None))
        # The mean over each sample period (an instant sample of a PWM'd force
        # aliases); the period's min-max as a band where the recording has it.
        force = run.get("force_mean_n", run["force_n"])
        if "force_min_n" in run and "force_max_n" in run:
            ax_force.fill_between(t, run["force_min_n"], run["force_max_n"], color=colour, alpha=0.15, linewidth=0)
        ax_force.plot(t, force, color=colour, linewidth=0.8, label=label or None)

    # A firmware run starts with the hand lifting the pendulum from hanging
    # (180 deg): shade that and scale the angle to the free pendulum.
    free_peak_deg = None
    for run in runs:
        held = run.get("held")
        if not held or not any(held):
            continue
        t = run["time_s"]
        release = max(i for i, h in enumerate(held) if h) + 1
        if release < len(t):
            shaded = any(p.get_label() == "held by hand" for p in ax_angle.patches)
            ax_angle.axvspan(t[0], t[release], color="0.85", linewidth=0,
                             label=None if shaded else "held by hand")
            peak = max(abs(a) for a in cut_after_fall(run)[0]["theta_deg"][release:] or [0.0])
            free_peak_deg = max(free_peak_deg or 0.0, peak)
    if free_peak_deg is not None and free_peak_deg < 90.0:
        limit = max(2.0, 1.3 * free_peak_deg)
        ax_angle.set_ylim(-limit, limit)
    if args.mark is not None:
        for ax in (ax_angle, ax_pos, ax_force):
            ax.axvline(args.mark, color="red", linewidth=1.0, linestyle="--",
                       label=(args.mark_label or None) if ax is ax_angle else None)
    ax_angle.set_ylabel("angle (deg)")
    ax_pos.set_ylabel("cart position (cm)")
    ax_force.set_ylabel("force (N), period mean")
    ax_force.set_xlabel("time (s)")
    if args.title:
        ax_angle.set_title(args.title)
    for ax in (ax_angle, ax_pos, ax_force):
        handles, _ = ax.get_legend_handles_labels()
        if handles:
            ax.legend(loc="best", fontsize=7)
    fig.tight_layout()

    out = args.out
    os.makedirs(os.path.dirname(os.path.abspath(out)), exist_ok=True)
    partial = out + ".partial"
    fig.savefig(partial, format="png", dpi=100, metadata={"Software": None})
    plt.close(fig)
    os.replace(partial, out)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
