#!/usr/bin/env python3
"""An animation of `cosim run` recordings: the cart on its track, the pendulum.

The scene (top): the track with its end stops, the cart, the pendulum, the
actuator's force on the cart as an arrow, the hand while it holds the pole,
pushes (disturb steps) as arrows at their point (cart, tip or centre of
mass) with their force, and a time readout. Below: the angle and the cart
position, drawn up to the frame's time. Several runs (a sweep's) are drawn
over each other, one colour each, the pendulums as translucent ghosts.

    animate_run.py SPEC.json --out FILE.mp4|FILE.gif [--fps 25] [--speed 1] [--dpi 100]

SPEC.json is what `cosim run --animate` writes beside the CSVs
(<stem>.animation.json): for each run its CSV (relative to SPEC.json), its
label, the pole length, the pivot-to-COM distance, the track limits, and its
disturb steps in scenario order (their point; the CSV says when each one
acts and with what force).

Frames: one per 1/fps of video; frame k shows simulated time k * speed / fps,
from 0 through the last sample, so a run of T s gives round(T fps / speed) + 1
frames and lasts that many / fps seconds. An .mp4 needs ffmpeg (matplotlib's
FFMpegWriter, H.264, bit-exact flags: the same run gives the same bytes); a
.gif is written with Pillow. $COSIM_FFMPEG names the ffmpeg to use.

Exit codes: 0 written, 2 bad input, 3 matplotlib is not installed, 4 no
ffmpeg for an .mp4 (nothing written), 5 no Pillow for a .gif.
"""
import argparse
import bisect
import json
import math
import os
import shutil
import sys

from plot_run import read_columns  # installed beside this script

CART_WIDTH_M = 0.08   # drawn size only: the plant's cart is a point mass
CART_HEIGHT_M = 0.035
STOP_WIDTH_M = 0.012
# Arrow lengths: this many metres per newton, and at most this long (the
# actuator's force reaches 12 N or more; pushes are about 1 N).
FORCE_M_PER_N = 0.012
FORCE_MAX_M = 0.15
PUSH_M_PER_N = 0.04
PUSH_MIN_M = 0.05
PUSH_MAX_M = 0.12
HAND_AT = 0.7  # where the hand grips the pole, as a fraction of its length


def fail(message, code=2):
    print(f"animate_run.py: {message}", file=sys.stderr)
    sys.exit(code)


def read_csv(path):
    columns = read_columns(path)  # plot_run.py's reader: the same CSV, the same errors
    for needed in ("held", "disturbance_cart_n", "disturbance_pendulum_n"):
        if needed not in columns:
            raise ValueError(f"{path}: no column {needed} (not a cosim recording?)")
    if not columns["time_s"]:
        raise ValueError(f"{path}: no samples")
    return columns


def pendulum_push_points(run, points):
    """For each sample, where the pendulum's push acts ('tip' or 'com'): the
    k-th time the pendulum force goes from zero to non-zero is the k-th
    pendulum disturb step of the scenario (steps act in their order)."""
    force = run["disturbance_pendulum_n"]
    where = []
    onset = -1
    current = points[0] if points else "com"
    for i, f in enumerate(force):
        if f != 0.0 and (i == 0 or force[i - 1] == 0.0):
            onset += 1
            if onset < len(points):
                current = points[onset]
        where.append(current)
    return where


def load(spec_path):
    with open(spec_path) as f:
        spec = json.load(f)
    base = os.path.dirname(os.path.abspath(spec_path))
    runs = []
    for entry in spec["runs"]:
        run = read_csv(os.path.join(base, entry["csv"]))
        run["label"] = entry.get("label", "")
        run["pole_length_m"] = float(entry["pole_length_m"])
        run["pivot_to_com_m"] = float(entry["pivot_to_com_m"])
        run["track"] = (float(entry["track_min_m"]), float(entry["track_max_m"]))
        points = [p["point"] for p in entry.get("pushes", []) if p["point"] in ("tip", "com")]
        run["push_point"] = pendulum_push_points(run, points)
        runs.append(run)
    if not runs:
        raise ValueError(f"{spec_path}: no runs")
    return spec.get("title", ""), runs


def quantized_gif_writer(animation):
    """matplotlib's PillowWriter keeps every frame as RGBA (2.5 MB at 800 x 800);
    this one keeps each as a 64-colour palette image (a quarter of that) and
    names the format, so the file can be written under a temporary name."""
    from io import BytesIO
    from PIL import Image
    median_cut = getattr(Image, "Quantize", Image).MEDIANCUT

    class QuantizedGifWriter(animation.PillowWriter):
        def grab_frame(self, **savefig_kwargs):
            buf = BytesIO()
            self.fig.savefig(buf, **{**savefig_kwargs, "format": "rgba", "dpi": self.dpi})
            frame = Image.frombuffer("RGBA", self.frame_size, buf.getbuffer(), "raw", "RGBA", 0, 1)
            self._frames.append(frame.convert("RGB").quantize(colors=64, method=median_cut))

        def finish(self):
            self._frames[0].save(self.outfile, format="GIF", save_all=True, append_images=self._frames[1:],
                                 duration=int(round(1000 / self.fps)), loop=0)

    return QuantizedGifWriter


def scene_limits(runs):
    """The x range the scene shows: the track with its stops when it is a
    bench-sized rail, else (a rail of metres) where the cart went."""
    longest = max(r["pole_length_m"] for r in runs)
    lo = min(min(r["cart_position_m"]) for r in runs) - 1.2 * longest
    hi = max(max(r["cart_position_m"]) for r in runs) + 1.2 * longest
    track_lo = min(r["track"][0] for r in runs) - CART_WIDTH_M / 2 - STOP_WIDTH_M - 0.02
    track_hi = max(r["track"][1] for r in runs) + CART_WIDTH_M / 2 + STOP_WIDTH_M + 0.02
    if track_hi - track_lo < 2.0:
        lo, hi = min(lo, track_lo), max(hi, track_hi)
    return lo, hi, longest


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("spec", help="<stem>.animation.json written by cosim run --animate")
    parser.add_argument("--out", required=True, help=".mp4 (ffmpeg) or .gif (Pillow)")
    parser.add_argument("--fps", type=float, default=25.0)
    parser.add_argument("--speed", type=float, default=1.0, help="simulated seconds per second of video")
    parser.add_argument("--dpi", type=float, default=100.0, help="the figure is 8 x 8 in: 100 gives 800 x 800")
    args = parser.parse_args(argv)
    if not (args.fps > 0 and args.speed > 0 and args.dpi > 0):
        fail(f"expected --fps, --speed and --dpi > 0, got {args.fps}, {args.speed}, {args.dpi}")
    mp4 = args.out.endswith(".mp4")
    if not mp4 and not args.out.endswith(".gif"):
        fail(f"expected an --out ending in .mp4 or .gif, got {args.out}")

    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        from matplotlib import animation
        from matplotlib.patches import FancyArrowPatch, Rectangle
    except ImportError:
        fail("needs matplotlib (Debian: apt-get install python3-matplotlib)", 3)
    ffmpeg = os.environ.get("COSIM_FFMPEG") or "ffmpeg"
    if mp4:
        if shutil.which(ffmpeg) is None:
            fail(f"no ffmpeg ({ffmpeg}) to write {args.out} (Debian: apt-get install ffmpeg)", 4)
        matplotlib.rcParams["animation.ffmpeg_path"] = shutil.which(ffmpeg)
    else:
        try:
            import PIL  # noqa: F401  (PillowWriter needs it)
        except ImportError:
            fail("a GIF needs Pillow (Debian: python3-pil)", 5)

    try:
        title, runs = load(args.spec)
    except (OSError, ValueError, KeyError, TypeError, json.JSONDecodeError) as e:
        fail(f"{args.spec}: {e}")

    end_s = max(r["time_s"][-1] for r in runs)
    frames = int(round(end_s * args.fps / args.speed)) + 1
    plt.rcParams.update({"font.size": 9, "axes.grid": True, "grid.alpha": 0.3})
    fig = plt.figure(figsize=(8.0, 8.0))
    grid = fig.add_gridspec(3, 1, height_ratios=[3, 1, 1], hspace=0.3)
    scene = fig.add_subplot(grid[0])
    ax_angle = fig.add_subplot(grid[1])
    ax_pos = fig.add_subplot(grid[2], sharex=ax_angle)
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]

    lo, hi, longest = scene_limits(runs)
    # Below the rail only as far as the pendulum ever hangs.
    lowest = min(min(math.cos(math.radians(a)) for a in r["theta_deg"]) * r["pole_length_m"] for r in runs)
    bottom, top = min(0.0, lowest) - 0.15 * longest - CART_HEIGHT_M, 1.3 * longest
    scene.grid(False)
    scene.set_yticks([])
    scene.set_xlabel("cart position (m)", labelpad=1)
    if title:
        scene.set_title(title)
    scene.axhline(-CART_HEIGHT_M / 2, color="0.5", linewidth=1.5, zorder=1)  # the rail
    for track in sorted({r["track"] for r in runs}):
        for x, side in ((track[0], -1), (track[1], 1)):
            left = x + side * CART_WIDTH_M / 2 + (0 if side > 0 else -STOP_WIDTH_M)
            scene.add_patch(Rectangle((left, -CART_HEIGHT_M), STOP_WIDTH_M, 2 * CART_HEIGHT_M,
                                      color="0.25", zorder=2))
    clock = scene.text(0.01, 0.96, "", transform=scene.transAxes, va="top", family="monospace")

    alpha = 1.0 if len(runs) == 1 else 0.55
    artists = []
    for i, run in enumerate(runs):
        c = colours[i % len(colours)]
        a = {}
        a["cart"] = scene.add_patch(Rectangle((0, 0), CART_WIDTH_M, CART_HEIGHT_M, facecolor=c, alpha=alpha,
                                              edgecolor="black", linewidth=0.6, zorder=3))
        a["pole"], = scene.plot([], [], color=c, linewidth=3, alpha=alpha, solid_capstyle="round", zorder=4,
                                label=run["label"] or None)
        a["bob"], = scene.plot([], [], "o", color=c, markersize=4, alpha=alpha, zorder=5)
        a["hand"], = scene.plot([], [], "s", color="#c58b5b", markersize=9, markeredgecolor="black", zorder=6)
        a["force"] = scene.add_patch(FancyArrowPatch((0, 0), (0, 0), arrowstyle="-|>", mutation_scale=12,
                                                     color=c, alpha=alpha, linewidth=2, zorder=3))
        a["push"] = scene.add_patch(FancyArrowPatch((0, 0), (0, 0), arrowstyle="-|>", mutation_scale=14,
                                                    color="crimson", linewidth=2.2, zorder=7))
        a["push_text"] = scene.text(0, 0, "", color="crimson", fontsize=8, ha="center", zorder=7)
        t = run["time_s"]
        a["angle"], = ax_angle.plot([], [], color=c, linewidth=1.0)
        a["pos"], = ax_pos.plot([], [], color=c, linewidth=1.0)
        a["x_cm"] = [x * 100.0 for x in run["cart_position_m"]]
        artists.append(a)
        # The traces' full extent fixes the axes, so they do not jump as they grow.
        ax_angle.plot(t, run["theta_deg"], color=c, linewidth=0.5, alpha=0.15)
        ax_pos.plot(t, a["x_cm"], color=c, linewidth=0.5, alpha=0.15)
    if any(r["label"] for r in runs):
        scene.legend(loc="upper right", fontsize=7)
    ax_angle.set_xlim(0.0, end_s)
    ax_angle.set_ylabel("angle (deg)")
    ax_pos.set_ylabel("cart (cm)")
    ax_pos.set_xlabel("time (s)")
    plt.setp(ax_angle.get_xticklabels(), visible=False)
    cursors = [ax.axvline(0.0, color="0.3", linewidth=0.8) for ax in (ax_angle, ax_pos)]
    fig.subplots_adjust(left=0.09, right=0.98, top=0.96, bottom=0.06)
    # Equal scales: the shorter range widened to fill the panel.
    box = scene.get_position()
    panel = box.width * fig.get_figwidth() / (box.height * fig.get_figheight())
    if (hi - lo) / (top - bottom) < panel:
        centre, half = (lo + hi) / 2, panel * (top - bottom) / 2
        lo, hi = centre - half, centre + half
    else:
        extra = (hi - lo) / panel - (top - bottom)
        bottom, top = bottom - extra / 2, top + extra / 2
    scene.set_xlim(lo, hi)
    scene.set_ylim(bottom, top)
    scene.set_aspect("equal", adjustable="box")

    def arrow(patch, start, end):
        patch.set_positions(start, end)
        patch.set_visible(abs(end[0] - start[0]) + abs(end[1] - start[1]) > 1e-4)

    def draw(sim_s):
        clock.set_text(f"t = {sim_s:6.2f} s" + ("" if args.speed == 1.0 else f"  (x{args.speed:g})"))
        for run, a in zip(runs, artists):
            t = run["time_s"]
            i = max(0, bisect.bisect_right(t, sim_s + 1e-9) - 1)
            x = run["cart_position_m"][i]
            theta = math.radians(run["theta_deg"][i])
            length = run["pole_length_m"]
            # theta 0 upright, positive anticlockwise: the top leans toward -x.
            ux, uy = -math.sin(theta), math.cos(theta)
            tip = (x + length * ux, length * uy)
            a["cart"].set_xy((x - CART_WIDTH_M / 2, -CART_HEIGHT_M / 2))
            a["pole"].set_data([x, tip[0]], [0.0, tip[1]])
            com = (x + run["pivot_to_com_m"] * ux, run["pivot_to_com_m"] * uy)
            a["bob"].set_data([tip[0]], [tip[1]])
            held = run["held"][i] != 0.0
            grip = (x + HAND_AT * length * ux, HAND_AT * length * uy)
            a["hand"].set_data([grip[0]] if held else [], [grip[1]] if held else [])
            force = run.get("force_mean_n", run["force_n"])[i]
            reach = math.copysign(min(FORCE_MAX_M, abs(force) * FORCE_M_PER_N), force)
            side = math.copysign(CART_WIDTH_M / 2, force)
            arrow(a["force"], (x + side, 0.0), (x + side + reach, 0.0))
            cart_push = run["disturbance_cart_n"][i]
            pole_push = run["disturbance_pendulum_n"][i]
            if pole_push != 0.0:
                at = tip if run["push_point"][i] == "tip" else com
                push, label = pole_push, f"{pole_push:+.2g} N at the {run['push_point'][i]}"
            elif cart_push != 0.0:  # on the cart's face, the side it comes from
                at = (x - math.copysign(CART_WIDTH_M / 2, cart_push), 0.0)
                push, label = cart_push, f"{cart_push:+.2g} N on the cart"
            else:
                at, push, label = (x, 0.0), 0.0, ""
            # A push is drawn ending at its point, from the side it comes from,
            # long enough to see however small.
            reach = 0.0 if push == 0.0 else math.copysign(
                min(PUSH_MAX_M, PUSH_MIN_M + abs(push) * PUSH_M_PER_N), push)
            arrow(a["push"], (at[0] - reach, at[1]), at)
            a["push_text"].set_position((at[0] - reach / 2, at[1] + 0.025))
            a["push_text"].set_text(label)
            a["angle"].set_data(t[:i + 1], run["theta_deg"][:i + 1])
            a["pos"].set_data(t[:i + 1], a["x_cm"][:i + 1])
        for cursor in cursors:
            cursor.set_xdata([sim_s, sim_s])

    out = args.out
    os.makedirs(os.path.dirname(os.path.abspath(out)), exist_ok=True)
    partial = out + ".partial"
    if mp4:
        # Bit-exact: no encoder version or creation time in the file.
        writer = animation.FFMpegWriter(fps=args.fps, codec="libx264",
                                        extra_args=["-pix_fmt", "yuv420p", "-preset", "veryfast",
                                                    "-fflags", "+bitexact", "-flags:v", "+bitexact",
                                                    "-map_metadata", "-1", "-f", "mp4"])
    else:
        writer = quantized_gif_writer(animation)(fps=args.fps)
    try:
        with writer.saving(fig, partial, args.dpi):
            for k in range(frames):
                draw(min(end_s, k * args.speed / args.fps))
                writer.grab_frame()
    except Exception as e:  # ffmpeg died, a full disk: no half file left behind
        if os.path.exists(partial):
            os.remove(partial)
        fail(f"writing {out} failed: {e}")
    plt.close(fig)
    os.replace(partial, out)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
