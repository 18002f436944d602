#!/usr/bin/env python3
"""The waves of a wave-flume run: first-harmonic height at each elevation
probe over a time window, against the target in summary.json's `waves`
section, the decay along the flume per wavelength, and the incident and
reflected waves from a pair of probes (Goda & Suzuki 1976).

    /usr/bin/python3 tools/wave_analysis.py OUT --window T0 T1 [--pair A B]
        [--early E0 E1] [--every N] [--json FILE]

OUT is the run's output folder (probes.csv, summary.json). Probes are the
scene's elevation probes; x is taken from the resolved scene. --every N
splits the window into successive windows of N wave periods and reports
each (a long run's wave height over time): per probe its height against the
target and against its own first window, and the largest change.
"""
import argparse
import csv
import json
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from floatsph_validation import wave_analysis as wa  # noqa: E402


def read_probes(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    header, data = rows[0], rows[1:]
    columns = {name: [float(r[i]) for r in data] for i, name in enumerate(header)}
    return columns


def analyse(out_dir, t0, t1, pair=None, early=None):
    summary = json.load(open(os.path.join(out_dir, "summary.json")))
    waves = summary.get("waves") or {}
    if not waves.get("period"):
        raise SystemExit("summary.json has no design wave (waves.period)")
    period, depth, height = waves["period"], waves["depth"], waves["height"]
    k, length = waves["wavenumber"], waves["wavelength"]
    face = waves["paddle_face_x"]
    omega = 2.0 * math.pi / period
    probes = read_probes(os.path.join(out_dir, "probes.csv"))
    result = {"window": [t0, t1], "target_height": height, "wavelength": length, "kh": k * depth,
              "probes": []}
    xs, hs = [], []
    for p in summary["scene"]["probes"]:
        if p["type"] != "elevation":
            continue
        _, c = wa.first_harmonic(probes["t"], probes[p["name"]], omega, t0, t1)
        h1 = 2.0 * abs(c)
        result["probes"].append({"name": p["name"], "x": p["x"],
                                 "wavelengths_from_paddle": (p["x"] - face) / length,
                                 "first_harmonic_height": h1, "ratio_to_target": h1 / height})
        xs.append(p["x"])
        hs.append(h1)
    if len(xs) >= 2:
        result["decay_per_wavelength"] = wa.decay_per_wavelength(xs, hs, length)
    if pair:
        a, b = (next(p for p in summary["scene"]["probes"] if p["name"] == n) for n in pair)
        _, c1 = wa.first_harmonic(probes["t"], probes[a["name"]], omega, t0, t1)
        _, c2 = wa.first_harmonic(probes["t"], probes[b["name"]], omega, t0, t1)
        late = wa.separate_complex(c1, c2, k, b["x"] - a["x"])
        inc, ref = abs(late[0]), abs(late[1])
        result["separation"] = {"probes": list(pair), "dx_over_L": (b["x"] - a["x"]) / length,
                                "incident_height": 2 * inc, "reflected_height": 2 * ref,
                                "reflection_coefficient": ref / inc}
        if early:
            _, e1 = wa.first_harmonic(probes["t"], probes[a["name"]], omega, *early)
            _, e2 = wa.first_harmonic(probes["t"], probes[b["name"]], omega, *early)
            first = wa.separate_complex(e1, e2, k, b["x"] - a["x"])
            result["paddle"] = {"early_window": list(early),
                                "early_incident_height": 2 * abs(first[0]),
                                "early_reflected_height": 2 * abs(first[1]),
                                "paddle_reflection_coefficient": wa.paddle_reflection(first, late)}
    return result


def over_windows(out_dir, t0, t1, every, pair=None):
    """analyse() over successive windows of `every` wave periods in [t0, t1]."""
    summary = json.load(open(os.path.join(out_dir, "summary.json")))
    period = (summary.get("waves") or {}).get("period")
    if not period:
        raise SystemExit("summary.json has no design wave (waves.period)")
    span = every * period
    count = int(math.floor((t1 - t0) / span + 1e-9))
    if count < 1:
        raise SystemExit("--every %g: the window holds less than %g periods" % (every, every))
    rows = [analyse(out_dir, t0 + i * span, t0 + (i + 1) * span, pair) for i in range(count)]
    names = [p["name"] for p in rows[0]["probes"]]
    change = {}
    for j, name in enumerate(names):
        first = rows[0]["probes"][j]["first_harmonic_height"]
        hs = [r["probes"][j]["first_harmonic_height"] for r in rows]
        change[name] = {"largest_change_from_first": max(abs(h / first - 1) for h in hs),
                        "range_over_mean": (max(hs) - min(hs)) / (sum(hs) / len(hs))}
    return {"every_periods": every, "windows": rows, "change": change}


def print_windows(w):
    rows = w["windows"]
    names = [p["name"] for p in rows[0]["probes"]]
    print("window (s)     " + "".join("%22s" % n for n in names) +
          ("   incident H  Kr" if "separation" in rows[0] else ""))
    for r in rows:
        line = "%6.2f-%6.2f " % tuple(r["window"])
        for j, p in enumerate(r["probes"]):
            first = rows[0]["probes"][j]["first_harmonic_height"]
            line += "  %.4g (%+5.1f %%, %+5.1f %%)" % (
                p["first_harmonic_height"], 100 * (p["ratio_to_target"] - 1),
                100 * (p["first_harmonic_height"] / first - 1))
        if "separation" in r:
            line += "   %.4g  %.3f" % (r["separation"]["incident_height"],
                                      r["separation"]["reflection_coefficient"])
        print(line)
    print("(each probe: H1, against the target, against its first window)")
    for n, c in w["change"].items():
        print("  %s: largest change from the first window %.1f %%, range %.1f %% of the mean" % (
            n, 100 * c["largest_change_from_first"], 100 * c["range_over_mean"]))


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("out")
    ap.add_argument("--window", nargs=2, type=float, required=True, metavar=("T0", "T1"))
    ap.add_argument("--pair", nargs=2, metavar=("A", "B"))
    ap.add_argument("--early", nargs=2, type=float, metavar=("E0", "E1"),
                    help="with --pair: a window before any wave came back; the paddle's own "
                         "reflection coefficient from it and --window (after one came back)")
    ap.add_argument("--every", type=float, metavar="N",
                    help="successive windows of N wave periods over --window, one line each")
    ap.add_argument("--json", help="also write the result to this file")
    args = ap.parse_args()
    if args.every:
        w = over_windows(args.out, args.window[0], args.window[1], args.every, args.pair)
        print_windows(w)
        if args.json:
            with open(args.json, "w") as f:
                json.dump(w, f, indent=1)
        return
    r = analyse(args.out, args.window[0], args.window[1], args.pair, args.early)
    print(f"target H = {r['target_height']:.4g} m, L = {r['wavelength']:.4g} m, kh = {r['kh']:.3f}, "
          f"window {r['window'][0]:g}-{r['window'][1]:g} s")
    for p in r["probes"]:
        print(f"  {p['name']:>12}: x = {p['x']:.3f} m ({p['wavelengths_from_paddle']:.2f} L), "
              f"H1 = {p['first_harmonic_height']:.4g} m ({100 * (p['ratio_to_target'] - 1):+.1f} %)")
    if "decay_per_wavelength" in r:
        print(f"  height change per wavelength: {100 * r['decay_per_wavelength']:+.2f} %")
    if "separation" in r:
        s = r["separation"]
        print(f"  {s['probes'][0]}/{s['probes'][1]} (dx = {s['dx_over_L']:.2f} L): incident "
              f"H = {s['incident_height']:.4g} m, reflected {s['reflected_height']:.4g} m, "
              f"Kr = {s['reflection_coefficient']:.3f}")
    if "paddle" in r:
        p = r["paddle"]
        print(f"  early {p['early_window'][0]:g}-{p['early_window'][1]:g} s: incident "
              f"H = {p['early_incident_height']:.4g} m, reflected {p['early_reflected_height']:.4g} m; "
              f"the paddle re-reflects {p['paddle_reflection_coefficient']:.3f} of what comes back")
    if args.json:
        with open(args.json, "w") as f:
            json.dump(r, f, indent=1)


if __name__ == "__main__":
    main()
