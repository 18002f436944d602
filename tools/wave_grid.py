#!/usr/bin/python3
"""Wave generation over a grid of relative depth kh and steepness H/L: one
piston-flume run per pair, the first-harmonic height at whole wavelengths
from the paddle against the target, and the height's decay per wavelength.

  /usr/bin/python3 tools/wave_grid.py run --work DIR [--kh 0.5,1,2,3]
      [--steepness 0.01,0.03,0.05] [--depth 0.25] [--per-depth 10]
      [--per-length 50] [--lengths 4] [--set KEY=VALUE ...] [--jobs 2]
      [--binary build/floatsph] [--csv FILE] [--plot FILE.png] [--dry-run]
  /usr/bin/python3 tools/wave_grid.py analyse --work DIR [--csv FILE] [--plot FILE.png]

Each flume (configs/wave_flume_2d.yaml's layout, `modern` preset): water
--depth deep; dp the finer of depth/--per-depth and L/--per-length, made
a whole number of layers of the depth (the lattice fills whole layers);
a piston paddle max(0.05 m, 4 dp) thick, its face at x = 0.125 m, with a
two-period ramp; elevation probes at 0.5 L and at 1 .. --lengths
wavelengths from the face, with a partner 0.23 L past the one at 2 L (the
Goda & Suzuki pair); a damping zone from --lengths + 0.5 L to + 2 L
(strength 10/s), the tank ending 0.1 L past it; c0 = 10 sqrt(g h).
The window is five periods, three periods after the ramp's end plus the
travel of the wave's front (group velocity) to the last probe.

CSV columns: kh, steepness, period_s, wavelength_m, height_m, ursell (H L^2
/ h^3), dp_m, per_depth, per_height, per_length, particles, window_s,
H_<n>L (first-harmonic height / target at n wavelengths), crest_trough_2L
(the mean crest-to-trough height per period at 2 L / target), incident_2L
(Goda & Suzuki), kr_2L, decay_per_L (exp of the slope of ln H over 1 .. n
L, minus 1), cpu_s_per_period, status.
"""
import argparse
import concurrent.futures
import csv
import math
import os
import sys

import numpy as np
import yaml

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
from floatsph_validation import runner  # noqa: E402
from floatsph_validation import wave_analysis as wa  # noqa: E402
import wave_analysis as flume_analysis  # noqa: E402  (tools/wave_analysis.py)

FACE = 0.125  # the paddle's face, m from the tank's left wall
PAIR_DX = 0.23  # the pair's spacing at 2 L, wavelengths


def wave_for(kh, steepness, depth):
    """(period, wavelength, height) of the wave with this kh and H/L."""
    k = kh / depth
    omega = math.sqrt(wa.G * k * math.tanh(kh))
    length = 2.0 * math.pi / k
    return 2.0 * math.pi / omega, length, steepness * length


def group_velocity(period, length, depth):
    k = 2.0 * math.pi / length
    c = length / period
    return 0.5 * c * (1.0 + 2.0 * k * depth / math.sinh(2.0 * k * depth))


def flume(kh, steepness, depth=0.25, per_depth=10, per_length=50, lengths=4):
    """(scene dict, info dict) of one grid point's flume."""
    period, length, height = wave_for(kh, steepness, depth)
    coarse = min(depth / per_depth, length / per_length)
    layers = max(1, int(math.ceil(depth / coarse - 1e-9)))
    dp = depth / layers
    paddle = max(0.05, 4.0 * dp)
    if paddle > FACE:
        raise ValueError("dp %.4g m needs a paddle %.3g m thick: more than the %.3g m behind "
                         "its face" % (dp, paddle, FACE))
    zone_start = FACE + (lengths + 0.5) * length
    zone_end = FACE + (lengths + 2.0) * length
    tank_end = zone_end + 0.1 * length
    top = depth + max(3.0 * height, 0.2 * depth)
    ramp = 2.0 * period
    probes = [{"name": "eta_05L", "type": "elevation", "x": round(FACE + 0.5 * length, 6)}]
    for n in range(1, lengths + 1):
        probes.append({"name": "eta_%dL" % n, "type": "elevation",
                       "x": round(FACE + n * length, 6)})
    probes.append({"name": "eta_2L_b", "type": "elevation",
                   "x": round(FACE + (2.0 + PAIR_DX) * length, 6)})
    c0 = 10.0 * math.sqrt(wa.G * depth)
    front = ramp + lengths * length / group_velocity(period, length, depth)
    t0 = front + 3.0 * period
    t1 = t0 + 5.0 * period
    name = "grid_kh%g_s%g" % (kh, steepness)
    scene = {
        "name": name,
        "dimension": 2,
        "gravity": [0, -wa.G],
        "time": {"end": round(t1 + 0.02 * period, 6), "output_interval": round(period, 6),
                 "probe_interval": round(period / 50.0, 6)},
        "fluid": {"density": 1000, "dp": dp, "sound_speed": round(c0, 6),
                  "blocks": [{"box": {"min": [FACE, 0.0], "max": [round(tank_end, 6), depth]}}]},
        "domain": {"tank": {"min": [0.0, 0.0], "max": [round(tank_end, 6), round(top, 6)],
                            "open_top": True}},
        "scheme": {"preset": "modern"},
        "bodies": [{"name": "paddle", "shape": {"type": "box", "size": [paddle, round(top, 6)]},
                    "position": [FACE - 0.5 * paddle, round(0.5 * top, 6)], "density": 1000,
                    "motion": "prescribed"}],
        "waves": {"paddle": "paddle", "type": "piston", "height": round(height, 8),
                  "period": round(period, 8), "depth": depth, "ramp": round(ramp, 8),
                  "absorption": "none"},
        "damping_zones": [{"start": round(zone_start, 6), "end": round(zone_end, 6),
                           "strength": 10}],
        "probes": probes,
        "output": {"particles": False},
    }
    steps = (t1 / (0.2 * 1.5 * dp / c0))
    particles = int(round((tank_end - FACE) / dp)) * layers
    info = {"kh": kh, "steepness": steepness, "period": period, "wavelength": length,
            "height": height, "ursell": height * length ** 2 / depth ** 3, "dp": dp,
            "per_depth": depth / dp, "per_height": height / dp, "per_length": length / dp,
            "window": [t0, t1], "lengths": lengths, "particles_estimate": particles,
            "steps_estimate": steps, "name": name}
    return scene, info


def crest_to_trough(t, eta, period, t0, t1):
    """The mean over the whole periods in [t0, t1] of max - min of eta."""
    t, eta = np.asarray(t, dtype=float), np.asarray(eta, dtype=float)
    heights = []
    start = t0
    while start + period <= t1 + 1e-9:
        keep = (t >= start) & (t < start + period)
        if keep.sum() >= 4:
            heights.append(eta[keep].max() - eta[keep].min())
        start += period
    return float(np.mean(heights)) if heights else float("nan")


def analyse_one(out_dir, info):
    """One run's row: heights at the probes over its window, the pair, the decay."""
    row = {k: info[k] for k in ("kh", "steepness", "period", "wavelength", "height", "ursell",
                                "dp", "per_depth", "per_height", "per_length")}
    row["window"] = "%.2f-%.2f" % tuple(info["window"])
    summary = runner.read_summary(out_dir)
    if not summary or summary.get("status") != "ok":
        row["status"] = (summary or {}).get("message") or "no summary.json"
        return row
    row["particles"] = summary["particles"]["fluid"]
    res = flume_analysis.analyse(out_dir, info["window"][0], info["window"][1],
                                 pair=("eta_2L", "eta_2L_b"))
    by_name = {p["name"]: p for p in res["probes"]}
    row["H_05L"] = by_name["eta_05L"]["ratio_to_target"]
    xs, hs = [], []
    for n in range(1, info["lengths"] + 1):
        p = by_name["eta_%dL" % n]
        row["H_%dL" % n] = p["ratio_to_target"]
        xs.append(p["x"])
        hs.append(p["first_harmonic_height"])
    # Crest to trough, period by period, at 2 L: the wave's height where the
    # first harmonic is not all of it (a nonlinear, high-Ursell wave).
    probes = runner.read_probes(out_dir)
    row["crest_trough_2L"] = crest_to_trough(probes["t"], probes["eta_2L"], info["period"],
                                             *info["window"]) / info["height"]
    row["incident_2L"] = res["separation"]["incident_height"] / info["height"]
    row["kr_2L"] = res["separation"]["reflection_coefficient"]
    row["decay_per_L"] = wa.decay_per_wavelength(xs, hs, info["wavelength"])
    periods = summary["sim_time"] / info["period"]
    row["cpu_s_per_period"] = summary["wall_seconds"] * summary.get("threads", 1) / periods
    row["status"] = "ok"
    return row


COLUMNS = ["kh", "steepness", "period_s", "wavelength_m", "height_m", "ursell", "dp_m",
           "per_depth", "per_height", "per_length", "particles", "window_s", "H_05L"]


def write_csv(path, rows, lengths):
    cols = COLUMNS + ["H_%dL" % n for n in range(1, lengths + 1)] + [
        "crest_trough_2L", "incident_2L", "kr_2L", "decay_per_L", "cpu_s_per_period", "status"]
    rename = {"period_s": "period", "wavelength_m": "wavelength", "height_m": "height",
              "dp_m": "dp", "window_s": "window"}
    tmp = path + ".tmp"
    with open(tmp, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(cols)
        for r in rows:
            out = []
            for c in cols:
                v = r.get(rename.get(c, c), "")
                out.append("%.6g" % v if isinstance(v, float) else v)
            w.writerow(out)
    os.replace(tmp, path)


def print_table(rows, lengths):
    head = "| kh | H/L | T (s) | per depth / H / L | Ursell | 0.5 L | " + " | ".join(
        "%d L" % n for n in range(1, lengths + 1)) + (" | crest-trough 2 L | incident 2 L | K_r | "
                                                 "per L | CPU s per T |")
    print(head)
    print("|" + "---|" * (head.count("|") - 1))
    for r in rows:
        if r.get("status") != "ok":
            print("| %g | %g | %.3f | %.0f / %.1f / %.0f | %.2g | %s |" % (
                r["kh"], r["steepness"], r["period"], r["per_depth"], r["per_height"],
                r["per_length"], r["ursell"], r.get("status")))
            continue
        cells = ["%+.1f %%" % (100 * (r["H_%dL" % n] - 1)) for n in range(1, lengths + 1)]
        print("| %g | %g | %.3f | %.0f / %.1f / %.0f | %.2g | %+.1f %% | %s | %+.1f %% | %+.1f %% | "
              "%.3f | %+.2f %% | %.0f |" % (
                  r["kh"], r["steepness"], r["period"], r["per_depth"], r["per_height"],
                  r["per_length"], r["ursell"], 100 * (r["H_05L"] - 1), " | ".join(cells),
                  100 * (r["crest_trough_2L"] - 1), 100 * (r["incident_2L"] - 1), r["kr_2L"],
                  100 * r["decay_per_L"], r["cpu_s_per_period"]))


def plot(path, rows, lengths):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(7, 4.5))
    for r in rows:
        if r.get("status") != "ok":
            continue
        xs = [0.5] + list(range(1, lengths + 1))
        ys = [r["H_05L"]] + [r["H_%dL" % n] for n in range(1, lengths + 1)]
        ax.plot(xs, ys, marker="o", label="kh %g, H/L %g" % (r["kh"], r["steepness"]))
    ax.axhspan(0.95, 1.05, color="0.9", zorder=0, label="within 5 %")
    ax.axhline(1.0, color="k", lw=0.8)
    ax.set_xlabel("distance from the paddle (wavelengths)")
    ax.set_ylabel("first-harmonic height / target")
    ax.legend(fontsize=7, ncol=2)
    ax.set_title("Piston flume, modern preset: wave height along the flume")
    fig.tight_layout()
    tmp = path + ".tmp.png"
    fig.savefig(tmp, dpi=110)
    os.replace(tmp, path)


def grid_points(args):
    return [(float(kh), float(s)) for kh in args.kh.split(",") for s in args.steepness.split(",")]


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("command", choices=["run", "analyse"])
    ap.add_argument("--work", required=True)
    ap.add_argument("--kh", default="0.5,1,2,3")
    ap.add_argument("--steepness", default="0.01,0.03,0.05")
    ap.add_argument("--depth", type=float, default=0.25)
    ap.add_argument("--per-depth", type=float, default=10)
    ap.add_argument("--per-length", type=float, default=50)
    ap.add_argument("--lengths", type=int, default=4)
    ap.add_argument("--set", action="append", default=[], metavar="KEY=VALUE")
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--binary")
    ap.add_argument("--csv")
    ap.add_argument("--plot")
    ap.add_argument("--dry-run", action="store_true",
                    help="write the scenes and print each one's size, run nothing")
    args = ap.parse_args()
    points = []
    os.makedirs(args.work, exist_ok=True)
    for kh, s in grid_points(args):
        scene, info = flume(kh, s, args.depth, args.per_depth, args.per_length, args.lengths)
        path = os.path.join(args.work, info["name"] + ".yaml")
        with open(path, "w") as f:
            yaml.safe_dump(scene, f, sort_keys=False)
        points.append((path, info))
        if args.dry_run:
            print("%s: dp %.4g m, %d fluid particles, about %.0f steps to %.2f s" % (
                info["name"], info["dp"], info["particles_estimate"], info["steps_estimate"],
                info["window"][1]))
    if args.dry_run:
        return
    out_of = lambda info: os.path.join(args.work, info["name"])  # noqa: E731
    if args.command == "run":
        binary = runner.find_binary(args.binary)
        with concurrent.futures.ThreadPoolExecutor(max_workers=max(1, args.jobs)) as pool:
            futures = [pool.submit(runner.run_case, binary, path, out_of(info), args.set, 1)
                       for path, info in points]
            for f in futures:
                f.result()
    rows = [analyse_one(out_of(info), info) for _, info in points]
    print_table(rows, args.lengths)
    if args.csv:
        write_csv(args.csv, rows, args.lengths)
    if args.plot:
        plot(args.plot, rows, args.lengths)


if __name__ == "__main__":
    main()
