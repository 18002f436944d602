#!/usr/bin/python3
"""Heave added mass a33 and damping b33 of a 2D section from a floatsph run
that forces it in heave (prescribed sinusoid with a ramp), against linear
potential theory (tools/radiation.py) for the same section and depth.

  /usr/bin/python3 tools/radiation_sph.py analyse OUT [--settle 1] [--json FILE]
  /usr/bin/python3 tools/radiation_sph.py sweep --xi 0.5:1.5:6 --work DIR
      [--scene configs/radiation_box_2d.yaml] [--dp 0.01] [--set KEY=VALUE ...]
      [--binary build/floatsph] [--threads 1] [--reuse] [--csv FILE] [--plot FILE.png]

analyse: OUT is the run's folder (summary.json, bodies.csv). The body is the
first prescribed sinusoid in heave; the section is its box (beam B, draft T
from the still-water level: the highest fluid block's top as the lattice
fills it, whole layers of dp above the floor) or its circle centred on that
level (B = 2R, T = R); the depth h is that level above the
tank floor. The hydrodynamic force is the fluid's heave force fz plus
rho g B z (z from the rest height), its first harmonic fitted with a constant
(the static buoyancy, reported against rho g A, A the immersed area) over
whole periods from `ramp + settle` periods to the end; the BEM is
tools/radiation.py's for the same rectangle or half circle.

sweep: one run per omega sqrt(B/2g) = xi of the scene (its body and depth),
with the tank, the damping zones (one wavelength long, 0.3 m from the body's
sides, strength 1.6 omega), the period, ramp (2 periods), end (8 periods) and
probe interval (T/50) set for each frequency; a table of SPH against BEM,
the wall time per period, and optionally the CSV and a plot.
"""
import argparse
import csv
import json
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

import numpy as np  # noqa: E402

from floatsph_validation import radiation_bem as rb  # noqa: E402
from floatsph_validation import radiation_fit as rf  # noqa: E402
from floatsph_validation import runner  # noqa: E402

GAP = 0.3       # m, from the body's side to a damping zone's start
WALL = 0.05     # m, from a zone's end to the tank wall
PERIODS = 8     # run length
RAMP = 2        # periods


def forced_body(scene):
    """(index, body) of the scene's heave-forced body."""
    for i, b in enumerate(scene["bodies"]):
        p = b.get("prescribed") or {}
        if b.get("motion") == "prescribed" and p.get("type") == "sinusoid":
            return i, b
    raise SystemExit("the scene has no body with a prescribed sinusoid")


def section(scene):
    """Shape, beam, draft, depth, rest height and still-water level of the
    forced body: a box, or a circle centred on the still-water line (the
    half-immersed circle the BEM takes; beam 2R, draft R)."""
    _, b = forced_body(scene)
    shape = b["shape"]["type"]
    floor = scene["domain"]["tank"]["min"][-1]
    level = runner.filled_level(scene)  # where the water stands, whole layers of dp
    zc = b["position"][-1]
    if shape == "box":
        beam, height = b["shape"]["size"][0], b["shape"]["size"][-1]
        draft = level - (zc - 0.5 * height)
        area = beam * draft
    elif shape == "circle":
        radius = b["shape"]["radius"]
        if abs(zc - level) > 1e-9 * radius:
            raise SystemExit("the forced circle must be centred on the still-water line")
        beam, draft = 2 * radius, radius
        area = 0.5 * math.pi * radius ** 2
    else:
        raise SystemExit("the forced body must be a box or a circle")
    return {"shape": shape, "beam": beam, "draft": draft, "area": area, "depth": level - floor, "rest_z": zc,
            "level": level}


def bem(sec, omega, rho, g):
    hull = rb.rectangle(sec["beam"], sec["draft"]) if sec["shape"] == "box" else rb.half_circle(sec["draft"])
    sol = rb.Solution(hull, omega, sec["depth"], rho, g)
    return sol.added_mass[1, 1], sol.damping[1, 1]


def analyse(out_dir, settle=1.0, with_bem=True):
    summary = runner.read_summary(out_dir)
    if summary is None:
        raise SystemExit("%s: no summary.json" % out_dir)
    scene = summary["scene"]
    _, body = forced_body(scene)
    p = body["prescribed"]
    period, ramp = p["period"], p.get("ramp", 0.0)
    omega = 2 * math.pi / period
    g = -scene["gravity"][-1]
    rho = scene["fluid"]["density"]
    sec = section(scene)
    rec = runner.read_bodies(out_dir)[body["name"]]
    t, z, fz = rec["t"], rec["z"] - sec["rest_z"], rec["fz"]
    c33 = rho * g * sec["beam"]
    t0, t1 = rf.whole_periods(t, period, ramp + settle * period)
    fit = rf.heave_coefficients(t, z, fz, omega, c33, t0, t1)
    unit_m = rho * sec["beam"] * sec["draft"]  # rho B T, kg/m
    r = {"out": out_dir, "omega": omega, "period": period, "xi": omega * math.sqrt(sec["beam"] / (2 * g)),
         "window": [t0, t1], "periods_fitted": round((t1 - t0) / period), **sec,
         "dp": summary["dp"], "particles": summary["particles"]["fluid"],
         "wall_seconds": summary["wall_seconds"], "sim_time": summary["sim_time"],
         "wall_seconds_per_period": summary["wall_seconds"] * period / summary["sim_time"],
         **fit, "static_buoyancy": rho * g * sec["area"],
         "a33_nd": fit["a33"] / unit_m, "b33_nd": fit["b33"] / (unit_m * omega)}
    r["mean_force_error"] = rf.relative_error(fit["mean_force"], r["static_buoyancy"])
    # The radiated waves at the elevation probes: the damping their energy flux
    # accounts for, b = rho g c_g (A_left^2 + A_right^2) / (w z_a)^2, beside the
    # force's (what the force's damping has beyond it is dissipated near the body).
    elev = [p for p in scene.get("probes", []) if p["type"] == "elevation"]
    if len(elev) >= 2:
        probes = runner.read_probes(out_dir)
        k = rb.wavenumber(omega, sec["depth"], g)
        amps = [abs(rf.harmonic(probes["t"], probes[p["name"]], omega, t0, t1)[1]) for p in elev[:2]]
        cg = rb.group_velocity(omega, k, sec["depth"])
        r["wave_amplitudes"] = amps
        r["b33_from_waves"] = rho * g * cg * (amps[0] ** 2 + amps[1] ** 2) / (omega * fit["heave_amplitude"]) ** 2
    if with_bem:
        a, b = bem(sec, omega, rho, g)
        r.update({"a33_bem": a, "b33_bem": b, "a33_error": rf.relative_error(fit["a33"], a),
                  "b33_error": rf.relative_error(fit["b33"], b),
                  # the error in b33 as a share of the whole radiation impedance |w^2 a + i w b|
                  "b33_error_of_impedance": omega * (fit["b33"] - b) / math.hypot(omega ** 2 * a, omega * b)})
    return r


def print_result(r):
    print("%s: xi = %.3f (omega %.4g rad/s, T %.4g s), window %.3f-%.3f s (%d periods), dp %g"
          % (r["out"], r["xi"], r["omega"], r["period"], r["window"][0], r["window"][1],
             r["periods_fitted"], r["dp"]))
    print("  heave amplitude %.4g m, force amplitude %.4g N/m, residual rms %.3g N/m, mean force %.4g N/m "
          "(rho g A %.4g, %+.1f %%)" % (r["heave_amplitude"], r["force_amplitude"], r["residual_rms"],
                                           r["mean_force"], r["static_buoyancy"], 100 * r["mean_force_error"]))
    line = "  a33 = %.4g kg/m (%.3f rho B T), b33 = %.4g kg/m/s (%.3f rho B T omega)" % (
        r["a33"], r["a33_nd"], r["b33"], r["b33_nd"])
    if "a33_bem" in r:
        line += "; BEM %.4g, %.4g: %+.1f %%, %+.1f %%" % (r["a33_bem"], r["b33_bem"], 100 * r["a33_error"],
                                                         100 * r["b33_error"])
    print(line)
    if "b33_from_waves" in r:
        print("  radiated waves %.4g, %.4g m: b33 from their energy flux %.4g kg/m/s" % (
            r["wave_amplitudes"][0], r["wave_amplitudes"][1], r["b33_from_waves"]))
    print("  wall time %.1f s, %.1f s per period" % (r["wall_seconds"], r["wall_seconds_per_period"]))


def frequency_sets(scene, xi, dp=None):
    """--set values that fit the tank, zones and timing to omega sqrt(B/2g) = xi."""
    i, body = forced_body(scene)
    sec = section(scene)
    g = -scene["gravity"][-1]
    omega = xi * math.sqrt(2 * g / sec["beam"])
    period = 2 * math.pi / omega
    length = 2 * math.pi / rb.wavenumber(omega, sec["depth"], g)
    xc = body["position"][0]
    start = 0.5 * sec["beam"] + GAP
    end = start + length
    half = end + WALL
    floor = scene["domain"]["tank"]["min"][-1]
    top = scene["domain"]["tank"]["max"][-1]
    f = lambda v: "%.6g" % v  # noqa: E731
    sets = ["domain.tank.min=[%s, %s]" % (f(xc - half), f(floor)),
            "domain.tank.max=[%s, %s]" % (f(xc + half), f(top)),
            "fluid.blocks[0].box.min=[%s, %s]" % (f(xc - half), f(floor)),
            "fluid.blocks[0].box.max=[%s, %s]" % (f(xc + half), f(sec["level"])),
            "bodies[%d].prescribed.period=%s" % (i, f(period)),
            "bodies[%d].prescribed.ramp=%s" % (i, f(RAMP * period)),
            "time.end=%s" % f(PERIODS * period),
            "time.output_interval=%s" % f(PERIODS * period),
            "time.probe_interval=%s" % f(period / 50),
            "damping_zones=[{start: %s, end: %s, strength: %s}, {start: %s, end: %s, strength: %s}]"
            % (f(xc + start), f(xc + end), f(1.6 * omega), f(xc - start), f(xc - end), f(1.6 * omega))]
    if dp is not None:
        sets.append("fluid.dp=%s" % f(dp))
    return sets, {"omega": omega, "period": period, "wavelength": length, "tank": 2 * half}


def read_scene(binary, scene_path, sets, work):
    """The resolved scene (every default filled in) from a one-step run's summary.json."""
    out = os.path.join(work, "resolved")
    rc, _ = runner.run_case(binary, scene_path, out, list(sets) + ["time.max_steps=1"])
    summary = runner.read_summary(out)
    if rc != 0 or summary is None:
        raise SystemExit("%s: floatsph exited %d (see %s/run.log)" % (scene_path, rc, out))
    return summary["scene"]


def xi_list(text):
    if ":" in text:
        a, b, n = text.split(":")
        return list(np.linspace(float(a), float(b), int(n)))
    return [float(v) for v in text.split(",")]


COLUMNS = ("xi", "omega", "period", "dp", "particles", "periods_fitted", "heave_amplitude", "a33", "a33_bem",
           "a33_error", "b33", "b33_bem", "b33_error", "b33_error_of_impedance", "a33_nd", "b33_nd",
           "mean_force_error", "residual_rms", "b33_from_waves", "wall_seconds", "wall_seconds_per_period")


def write_csv(path, rows):
    tmp = path + ".tmp"
    with open(tmp, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(COLUMNS)
        for r in rows:
            w.writerow(["%.6g" % r.get(c, float("nan")) for c in COLUMNS])
    os.replace(tmp, path)


def plot(path, rows, scene_sec, rho, g):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    beam, draft, depth = scene_sec["beam"], scene_sec["draft"], scene_sec["depth"]
    xs = np.linspace(0.4, 1.6, 25)
    om = xs * math.sqrt(2 * g / beam)
    ab = np.array([bem(scene_sec, w, rho, g) for w in om])
    unit = rho * beam * draft
    fig, ax = plt.subplots(1, 2, figsize=(9, 3.6))
    ax[0].plot(xs, ab[:, 0] / unit, "k-", label="BEM (tools/radiation.py)")
    ax[1].plot(xs, ab[:, 1] / (unit * om), "k-", label="BEM (tools/radiation.py)")
    x = [r["xi"] for r in rows]
    ax[0].plot(x, [r["a33_nd"] for r in rows], "o", label="SPH dp %g" % rows[0]["dp"])
    ax[1].plot(x, [r["b33_nd"] for r in rows], "o", label="SPH dp %g" % rows[0]["dp"])
    ax[0].set_ylabel(r"$a_{33} / \rho B T$")
    ax[1].set_ylabel(r"$b_{33} / \rho B T \omega$")
    for a in ax:
        a.set_xlabel(r"$\omega \sqrt{B / 2g}$")
        a.grid(alpha=0.3)
        a.legend(fontsize=8)
    name = "Rectangle B/T = %g" % (beam / draft) if scene_sec["shape"] == "box" else "Half-immersed circle"
    fig.suptitle("%s, h/T = %g, heave amplitude %g T" % (
        name, depth / draft, rows[0]["heave_amplitude"] / draft), fontsize=10)
    fig.tight_layout()
    tmp = path + ".tmp.png"
    fig.savefig(tmp, dpi=110)
    os.replace(tmp, path)


def sweep(a):
    binary = runner.find_binary(a.binary)
    base_sets = list(a.set or [])
    scene = read_scene(binary, a.scene, base_sets, a.work)
    rows = []
    for xi in xi_list(a.xi):
        sets, info = frequency_sets(scene, xi, a.dp)
        out = os.path.join(a.work, "xi_%.3f" % xi)
        print("xi = %.3f: T = %.4g s, L = %.4g m, tank %.3g m" % (
            xi, info["period"], info["wavelength"], info["tank"]), flush=True)
        runner.run_unless_done(binary, a.scene, out, base_sets + sets, a.threads, a.reuse)
        r = analyse(out, a.settle)
        print_result(r)
        rows.append(r)
        if a.csv:
            write_csv(a.csv, rows)
    if a.plot:
        plot(a.plot, rows, section(scene), scene["fluid"]["density"], -scene["gravity"][-1])
    return rows


def main(argv=None):
    ap = argparse.ArgumentParser(prog="radiation_sph.py", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = ap.add_subparsers(dest="cmd", required=True)
    an = sub.add_parser("analyse", help="a33 and b33 of one run")
    an.add_argument("out")
    an.add_argument("--settle", type=float, default=1.0, help="periods after the ramp left out (default 1)")
    an.add_argument("--json", help="also write the result to this file")
    sw = sub.add_parser("sweep", help="run and analyse several frequencies")
    sw.add_argument("--xi", required=True, help="omega sqrt(B/2g): 'a:b:n' or 'x1,x2,...'")
    sw.add_argument("--work", required=True, help="folder for the runs (one per frequency)")
    sw.add_argument("--scene", default=os.path.join(runner.SOURCE_DIR, "configs", "radiation_box_2d.yaml"))
    sw.add_argument("--dp", type=float)
    sw.add_argument("--set", action="append", help="more --set overrides for every run")
    sw.add_argument("--binary")
    sw.add_argument("--threads", type=int, default=1)
    sw.add_argument("--settle", type=float, default=1.0)
    sw.add_argument("--reuse", action="store_true", help="analyse a finished run again instead of rerunning it")
    sw.add_argument("--csv")
    sw.add_argument("--plot")
    a = ap.parse_args(argv)
    if a.cmd == "analyse":
        r = analyse(a.out, a.settle)
        print_result(r)
        if a.json:
            with open(a.json, "w") as f:
                json.dump(r, f, indent=1)
    else:
        sweep(a)
    return 0


if __name__ == "__main__":
    sys.exit(main())
