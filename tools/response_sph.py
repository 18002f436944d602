#!/usr/bin/python3
"""Heave and roll of a freely floating 2D section in regular waves from a
floatsph run, per wave amplitude, against linear potential theory
(tools/radiation.py's response, with the body's centre of gravity, inertia
and sway spring), and its mean sway drift against Maruo's drift force.

  /usr/bin/python3 tools/response_sph.py analyse OUT [--periods 5] [--empty DIR] [--json FILE]
  /usr/bin/python3 tools/response_sph.py windows OUT [--every 5] [--body NAME] [--json FILE]
      [--plot FILE.png]
  /usr/bin/python3 tools/response_sph.py sweep --periods-list 0.7,0.8,... --work DIR
      [--scene configs/wave_response_box_2d.yaml] [--dp D] [--set KEY=VALUE ...]
      [--binary build/floatsph] [--threads 1] [--empty] [--reuse] [--csv FILE] [--plot FILE.png]
      [--length 11] [--periods 5] [--extra-b33 B]

analyse: OUT is the run's folder (summary.json with the `waves` section,
bodies.csv, probes.csv, moorings.csv). The body is the scene's first free
box; its section is the box below the still-water level (the depth from
`waves`), its mass, centre of gravity and roll inertia the scene's, the
spring the linear mooring on it (stiffness k1). First harmonics at the wave
frequency over the last --periods whole periods of the record: heave of the
centre of gravity, roll (from the quaternion), and the incident and reflected
waves from the scene's first two elevation probes (Goda & Suzuki 1976). The
motions are divided by the measured incident amplitude (and, beside it, by
the target H/2). Drift: the mean sway offset over the window and the mean
spring force k x it, against (1/2) rho g A^2 R^2 (1 + 2kh / sinh 2kh).

windows: a long run's record in successive windows of --every wave periods,
from the first whole period after the waves reach the body to the end: per
window the body's heave, roll and sway amplitudes (first harmonics) and mean
sway offset, and each mooring line's (moorings.csv) mean tension and tension
amplitude (first harmonic) and largest tension; then each quantity's
largest change from the first window; --plot draws the body's sway and heave
and the line tensions over the whole run. For a moored body in waves over
many periods (configs/moored_box_waves_2d.yaml).

sweep: one run per wave period: the paddle's period and ramp (2 periods),
the body 1.5 wavelengths from the paddle's face, the probes 0.5 and 0.75
wavelengths from it, a damping zone one wavelength long 0.3 m past the
body (strength 1.6 omega), the run 11 periods long (--length), probes every T/50.
With --empty each period also runs the flume without the body (the paddle
alone) with a probe at the body's x, and the motions are divided as well by
the wave found there over the same window (`*_rao_body`): the wave the body
meets, where the incident wave of the probe pair is measured half a
wavelength and more upstream of it and loses height on the way.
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
from floatsph_validation import wave_analysis as wa  # noqa: E402

BODY_AT = 1.5   # wavelengths from the paddle's face
PROBES_AT = (0.5, 0.75)
GAP = 0.3
WALL = 0.05
PERIODS = 11
RAMP = 2
EMPTY_PROBE = "eta_at_body"  # the empty flume's probe at the body's x


def free_body(scene):
    for i, b in enumerate(scene["bodies"]):
        if b.get("motion") == "free" and b["shape"]["type"] == "box":
            return i, b
    raise SystemExit("the scene has no free box")


def body_model(scene, waves):
    """Section, mass, centre of gravity (from the waterline centre), inertia and spring."""
    i, b = free_body(scene)
    beam, height = b["shape"]["size"][0], b["shape"]["size"][-1]
    com = b.get("center_of_mass") or [0.0, 0.0]
    floor = scene["domain"]["tank"]["min"][-1]
    level = floor + waves["depth"]
    centre_z = b["position"][-1] - com[-1]  # the box centre
    draft = level - (centre_z - 0.5 * height)
    zg = b["position"][-1] - level
    inertia = b["inertia"] if not isinstance(b["inertia"], list) else b["inertia"][1][1]
    spring, spring_z = 0.0, None
    for m in scene.get("moorings", []):
        if m["body"] == b["name"] and m["law"] == "linear":
            spring += m["k1"]
            spring_z = m["anchor"][-1] - level
    return {"index": i, "name": b["name"], "beam": beam, "draft": draft, "mass": b["mass"] if "mass" in b else
            b["density"] * beam * height, "zg": zg, "inertia": inertia, "spring": spring,
            "spring_z": spring_z, "rest_x": b["position"][0], "rest_z": b["position"][-1], "level": level}


def roll_angle(qw, qy):
    """Rotation about y in 2D (unwrapped), rad."""
    return np.unwrap(2.0 * np.arctan2(np.asarray(qy), np.asarray(qw)))


def linear_theory(model, omega, depth, rho, g, amplitude, extra_b33=0.0):
    """The linear response; with extra_b33 (kg/m/s), also the heave response
    with that much more heave damping (`heave_rao_extra_b33`)."""
    s = rb.Solution(rb.rectangle(model["beam"], model["draft"]), omega, depth, rho, g)
    cog = (0.0, model["zg"])
    xi = rb.response(s, model["mass"], model["inertia"], cog, model["spring"], model["spring_z"])
    out = {"heave_rao_bem": abs(xi[1]), "roll_rao_bem": abs(xi[2]),
           "sway_rao_bem": abs(xi[0] - model["zg"] * xi[2]),
           "drift_force_bem": s.drift_force(xi, amplitude)}
    if extra_b33:
        s.damping = s.damping.copy()
        s.damping[1, 1] += extra_b33
        xe = rb.response(s, model["mass"], model["inertia"], cog, model["spring"], model["spring_z"])
        out["heave_rao_extra_b33"] = abs(xe[1])
    return out


def analyse(out_dir, periods=5, empty_dir=None):
    summary = runner.read_summary(out_dir)
    if summary is None:
        raise SystemExit("%s: no summary.json" % out_dir)
    scene, waves = summary["scene"], summary["waves"]
    period, height, depth, k = waves["period"], waves["height"], waves["depth"], waves["wavenumber"]
    omega = 2 * math.pi / period
    rho, g = scene["fluid"]["density"], -scene["gravity"][-1]
    model = body_model(scene, waves)
    rec = runner.read_bodies(out_dir)[model["name"]]
    t = rec["t"]
    t0, t1 = rf.whole_periods(t, period, t[-1] - periods * period - 1e-9)
    arrival = waves["ramp"] + (model["rest_x"] - waves["paddle_face_x"]) / waves["group_speed"]
    _, zc = rf.harmonic(t, rec["z"] - model["rest_z"], omega, t0, t1)
    _, rc = rf.harmonic(t, roll_angle(rec["qw"], rec["qy"]), omega, t0, t1)
    _, xc = rf.harmonic(t, rec["x"] - model["rest_x"], omega, t0, t1)
    keep = (t > t0) & (t <= t1)
    offset = float(np.mean(rec["x"][keep] - model["rest_x"]))
    probes = runner.read_probes(out_dir)
    elev = [p for p in scene["probes"] if p["type"] == "elevation"][:2]
    _, c1 = wa.first_harmonic(probes["t"], probes[elev[0]["name"]], omega, t0, t1)
    _, c2 = wa.first_harmonic(probes["t"], probes[elev[1]["name"]], omega, t0, t1)
    inc, ref = wa.separate(c1, c2, k, elev[1]["x"] - elev[0]["x"])
    r = {"out": out_dir, "period": period, "omega": omega, "kh": k * depth, "wave_height": height,
         "window": [t0, t1], "waves_arrive": arrival, "incident_amplitude": inc,
         "reflected_amplitude": ref, "incident_over_target": inc / (0.5 * height),
         "heave_amplitude": abs(zc), "roll_amplitude_deg": math.degrees(abs(rc)), "sway_amplitude": abs(xc),
         "heave_rao": abs(zc) / inc, "roll_rao": abs(rc) / inc, "sway_rao": abs(xc) / inc,
         "heave_rao_target": abs(zc) / (0.5 * height), "roll_rao_target": abs(rc) / (0.5 * height),
         "mean_sway_offset": offset, "mean_spring_force": model["spring"] * offset,
         "dp": summary["dp"], "particles": summary["particles"]["fluid"],
         "wall_seconds": summary["wall_seconds"],
         "wall_seconds_per_period": summary["wall_seconds"] * period / summary["sim_time"],
         "draft": model["draft"], "zg": model["zg"]}
    r.update(linear_theory(model, omega, depth, rho, g, inc))
    for m in ("heave", "roll", "sway"):
        r[m + "_error"] = rf.relative_error(r[m + "_rao"], r[m + "_rao_bem"])
    if empty_dir is not None:
        # The empty flume's wave at the body's x over the same window.
        ep = runner.read_probes(empty_dir)
        if EMPTY_PROBE not in ep:
            raise SystemExit("%s: no probe %s (not an --empty run)" % (empty_dir, EMPTY_PROBE))
        _, cb = wa.first_harmonic(ep["t"], ep[EMPTY_PROBE], omega, t0, t1)
        _, e1 = wa.first_harmonic(ep["t"], ep[elev[0]["name"]], omega, t0, t1)
        _, e2 = wa.first_harmonic(ep["t"], ep[elev[1]["name"]], omega, t0, t1)
        r["empty_incident_amplitude"] = wa.separate(e1, e2, k, elev[1]["x"] - elev[0]["x"])[0]
        r["amplitude_at_body"] = abs(cb)
        r["body_over_incident"] = abs(cb) / r["empty_incident_amplitude"]
        for m, v in (("heave", abs(zc)), ("roll", abs(rc)), ("sway", abs(xc))):
            r[m + "_rao_body"] = v / abs(cb)
            r[m + "_error_body"] = rf.relative_error(r[m + "_rao_body"], r[m + "_rao_bem"])
    return r


def read_moorings(out_dir):
    """moorings.csv as {line: {column: np.array}}."""
    path = os.path.join(out_dir, "moorings.csv")
    out = {}
    if not os.path.isfile(path):
        return out
    with open(path, newline="") as f:
        for row in csv.DictReader(f):
            d = out.setdefault(row["line"], {})
            for k in ("t", "tension"):
                d.setdefault(k, []).append(float(row[k]))
    return {n: {k: np.array(v) for k, v in d.items()} for n, d in out.items()}


def windows(out_dir, every=5, body=None):
    summary = runner.read_summary(out_dir)
    if summary is None:
        raise SystemExit("%s: no summary.json" % out_dir)
    scene, waves = summary["scene"], summary["waves"]
    period = waves["period"]
    omega = 2 * math.pi / period
    if body is None:
        body = free_body(scene)[1]["name"]
    spec = next((b for b in scene["bodies"] if b["name"] == body), None)
    if spec is None:
        raise SystemExit("%s: no body %s" % (out_dir, body))
    rec = runner.read_bodies(out_dir)[body]
    t = rec["t"]
    x0, z0 = spec["position"][0], spec["position"][-1]
    arrival = waves["ramp"] + (x0 - waves["paddle_face_x"]) / waves["group_speed"]
    start = math.ceil(arrival / period - 1e-9) * period
    span = every * period
    count = int(math.floor((t[-1] - start) / span + 1e-9))
    if count < 1:
        raise SystemExit("%s: the record holds no window of %g periods after %.3g s" %
                         (out_dir, every, start))
    roll = roll_angle(rec["qw"], rec["qy"])
    lines = read_moorings(out_dir)
    rows = []
    for i in range(count):
        t0, t1 = start + i * span, start + (i + 1) * span
        _, zc = rf.harmonic(t, rec["z"] - z0, omega, t0, t1)
        _, rc = rf.harmonic(t, roll, omega, t0, t1)
        xm, xc = rf.harmonic(t, rec["x"] - x0, omega, t0, t1)
        r = {"window": [t0, t1], "heave": abs(zc), "roll_deg": math.degrees(abs(rc)),
             "sway": abs(xc), "mean_sway_offset": xm, "lines": {}}
        for name, ln in lines.items():
            mean, tc = rf.harmonic(ln["t"], ln["tension"], omega, t0, t1)
            keep = (ln["t"] > t0) & (ln["t"] <= t1)
            r["lines"][name] = {"mean": mean, "amplitude": abs(tc),
                                "largest": float(np.max(ln["tension"][keep]))}
        rows.append(r)
    first = rows[0]
    change = {k: max(abs(r[k] / first[k] - 1) for r in rows) if first[k] else 0.0
              for k in ("heave", "roll_deg", "sway")}
    for name in lines:
        for k in ("mean", "amplitude"):
            ref = first["lines"][name][k]
            change["%s_%s" % (name, k)] = max(abs(r["lines"][name][k] / ref - 1) for r in rows)
    return {"out": out_dir, "body": body, "period": period, "every_periods": every,
            "waves_arrive": arrival, "windows": rows, "largest_change_from_first": change}


def plot_record(path, out_dir, body=None):
    """The body's sway and heave (from rest) and each mooring line's tension over the run."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    scene = runner.read_summary(out_dir)["scene"]
    if body is None:
        body = free_body(scene)[1]["name"]
    spec = next(b for b in scene["bodies"] if b["name"] == body)
    rec = runner.read_bodies(out_dir)[body]
    lines = read_moorings(out_dir)
    fig, ax = plt.subplots(2 if lines else 1, 1, figsize=(9, 5.5 if lines else 3), sharex=True,
                           squeeze=False)
    ax = ax[:, 0]
    ax[0].plot(rec["t"], 1e3 * (rec["x"] - spec["position"][0]), lw=0.6, label="sway (mm)")
    ax[0].plot(rec["t"], 1e3 * (rec["z"] - spec["position"][-1]), lw=0.6, label="heave (mm)")
    ax[0].set_ylabel("%s from rest (mm)" % body)
    for name, ln in lines.items():
        ax[1].plot(ln["t"], ln["tension"], lw=0.6, label=name)
    if lines:
        ax[1].set_ylabel("tension (N, per m in 2D)")
    ax[-1].set_xlabel("t (s)")
    for a in ax:
        a.grid(alpha=0.3)
        a.legend(fontsize=8, loc="upper left")
    fig.tight_layout()
    tmp = path + ".tmp.png"
    fig.savefig(tmp, dpi=90)
    os.replace(tmp, path)


def print_windows(w):
    print("%s: body %s, T = %g s, windows of %g periods from %.2f s (waves at the body from %.2f s)"
          % (w["out"], w["body"], w["period"], w["every_periods"], w["windows"][0]["window"][0],
             w["waves_arrive"]))
    names = list(w["windows"][0]["lines"])
    print("window (s)       heave (mm)  roll (deg)  sway (mm)  sway offset (mm)" +
          "".join("  %s mean/ampl/max (N)" % n for n in names))
    for r in w["windows"]:
        line = "%6.2f-%6.2f  %9.3f  %10.3f  %9.3f  %16.3f" % (
            r["window"][0], r["window"][1], 1e3 * r["heave"], r["roll_deg"], 1e3 * r["sway"],
            1e3 * r["mean_sway_offset"])
        for n in names:
            ln = r["lines"][n]
            line += "  %8.4f/%.4f/%.4f" % (ln["mean"], ln["amplitude"], ln["largest"])
        print(line)
    print("largest change from the first window: " + ", ".join(
        "%s %.1f %%" % (k, 100 * v) for k, v in w["largest_change_from_first"].items()))


def print_result(r):
    body_line = ""
    if "amplitude_at_body" in r:
        body_line = ("\n  empty flume: incident A %.4g m at the probes, %.4g m at the body's x (%.3f);"
                     " by it heave/A %.3f (%+.1f %%), roll/A %.1f deg/m (%+.1f %%), sway/A %.3f (%+.1f %%)"
                     % (r["empty_incident_amplitude"], r["amplitude_at_body"],
                        r["body_over_incident"], r["heave_rao_body"], 100 * r["heave_error_body"],
                        math.degrees(r["roll_rao_body"]), 100 * r["roll_error_body"],
                        r["sway_rao_body"], 100 * r["sway_error_body"]))
    print("%s: T = %.4g s (kh %.3f), window %.2f-%.2f s (waves at the body from %.2f s), dp %g"
          % (r["out"], r["period"], r["kh"], r["window"][0], r["window"][1], r["waves_arrive"], r["dp"]))
    print("  incident A %.4g m (%.3f of H/2), reflected %.3g m" % (
        r["incident_amplitude"], r["incident_over_target"], r["reflected_amplitude"]))
    print("  heave/A %.3f (BEM %.3f, %+.1f %%), roll/A %.1f deg/m (BEM %.1f, %+.1f %%), sway/A %.3f "
          "(BEM %.3f, %+.1f %%)" % (r["heave_rao"], r["heave_rao_bem"], 100 * r["heave_error"],
                                    math.degrees(r["roll_rao"]), math.degrees(r["roll_rao_bem"]),
                                    100 * r["roll_error"], r["sway_rao"], r["sway_rao_bem"],
                                    100 * r["sway_error"]))
    print("  mean sway offset %.3g mm, spring force %.3g N/m (Maruo drift %.3g N/m)" % (
        1e3 * r["mean_sway_offset"], r["mean_spring_force"], r["drift_force_bem"]))
    print("  wall time %.0f s, %.1f s per period%s" % (r["wall_seconds"], r["wall_seconds_per_period"],
                                                   body_line))


def period_sets(scene, period, dp=None, run_periods=PERIODS):
    i, body = free_body(scene)
    depth = None
    for blk in scene["fluid"]["blocks"]:
        depth = blk["box"]["max"][-1] - scene["domain"]["tank"]["min"][-1]
    g = -scene["gravity"][-1]
    omega = 2 * math.pi / period
    length = 2 * math.pi / rb.wavenumber(omega, depth, g)
    face = scene["fluid"]["blocks"][0]["box"]["min"][0]
    xb = face + BODY_AT * length
    half = 0.5 * body["shape"]["size"][0]
    start = xb + half + GAP
    end = start + length
    wall = end + WALL
    floor, top = scene["domain"]["tank"]["min"][-1], scene["domain"]["tank"]["max"][-1]
    f = lambda v: "%.6g" % v  # noqa: E731
    sets = ["domain.tank.max=[%s, %s]" % (f(wall), f(top)),
            "fluid.blocks[0].box.max=[%s, %s]" % (f(wall), f(floor + depth)),
            "bodies[%d].position=[%s, %s]" % (i, f(xb), f(body["position"][-1])),
            "waves.period=%s" % f(period), "waves.ramp=%s" % f(RAMP * period),
            "time.end=%s" % f(run_periods * period),
            "time.output_interval=%s" % f(run_periods * period),
            "time.probe_interval=%s" % f(period / 50),
            "damping_zones=[{start: %s, end: %s, strength: %s}]" % (f(start), f(end), f(1.6 * omega))]
    for j, m in enumerate(scene.get("moorings", [])):
        if m["body"] == body["name"]:
            dx = m["anchor"][0] - body["position"][0]
            sets.append("moorings[%d].anchor=[%s, %s]" % (j, f(xb + dx), f(m["anchor"][-1])))
    elev = [j for j, p in enumerate(scene["probes"]) if p["type"] == "elevation"][:2]
    for j, at in zip(elev, PROBES_AT):
        sets.append("probes[%d].x=%s" % (j, f(face + at * length)))
    if dp is not None:
        sets.append("fluid.dp=%s" % f(dp))
    # The empty flume: the paddle alone, the probe pair, one more at the body's x.
    paddle = next(b for b in scene["bodies"] if b["name"] == scene["waves"]["paddle"])
    keep = {k: paddle[k] for k in ("name", "shape", "position", "density", "motion")}
    probes = [{"name": scene["probes"][j]["name"], "type": "elevation",
               "x": float(f(face + at * length))} for j, at in zip(elev, PROBES_AT)]
    probes.append({"name": EMPTY_PROBE, "type": "elevation", "x": float(f(xb))})
    empty = [v for v in sets if not v.startswith(("bodies[", "moorings[", "probes["))]
    empty += ["bodies=" + json.dumps([keep]), "moorings=[]", "probes=" + json.dumps(probes)]
    return sets, {"wavelength": length, "flume": wall, "empty_sets": empty}


def read_scene(binary, scene_path, sets, work):
    out = os.path.join(work, "resolved")
    rc, _ = runner.run_case(binary, scene_path, out, list(sets) + ["time.max_steps=1"])
    summary = runner.read_summary(out)
    if rc != 0 or summary is None:
        raise SystemExit("%s: floatsph exited %d (see %s/run.log)" % (scene_path, rc, out))
    return summary["scene"]


EMPTY_COLUMNS = ("empty_incident_amplitude", "amplitude_at_body", "body_over_incident",
                 "heave_rao_body", "heave_error_body", "roll_rao_body", "roll_error_body",
                 "sway_rao_body", "sway_error_body")
COLUMNS = ("period", "kh", "dp", "particles", "incident_amplitude", "incident_over_target",
           "reflected_amplitude", "heave_rao", "heave_rao_bem", "heave_error", "roll_rao", "roll_rao_bem",
           "roll_error", "sway_rao", "sway_rao_bem", "sway_error", "heave_rao_target", "roll_rao_target",
           "mean_sway_offset", "mean_spring_force", "drift_force_bem", "wall_seconds",
           "wall_seconds_per_period")


def write_csv(path, rows):
    tmp = path + ".tmp"
    cols = COLUMNS + (EMPTY_COLUMNS if all("amplitude_at_body" in r for r in rows) else ())
    with open(tmp, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(cols)
        for r in rows:
            w.writerow(["%.6g" % r[c] for c in cols])
    os.replace(tmp, path)


def plot(path, rows, scene, waves_depth, extra_b33=0.0):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    model = body_model(scene, {"depth": waves_depth})
    rho, g = scene["fluid"]["density"], -scene["gravity"][-1]
    ts = np.linspace(0.6, 2.0, 141)
    th = [linear_theory(model, 2 * math.pi / T, waves_depth, rho, g, 1.0, extra_b33) for T in ts]
    fig, ax = plt.subplots(1, 2, figsize=(10, 3.8))
    ax[0].plot(ts, [x["heave_rao_bem"] for x in th], "k-", label="linear theory (tools/radiation.py)")
    if extra_b33:
        ax[0].plot(ts, [x["heave_rao_extra_b33"] for x in th], "k--",
                   label="linear theory, b33 + %g kg/m/s" % extra_b33)
    ax[1].plot(ts, [math.degrees(x["roll_rao_bem"]) for x in th], "k-", label="linear theory")
    T = [r["period"] for r in rows]
    dp = rows[0]["dp"]
    ax[0].plot(T, [r["heave_rao"] for r in rows], "o", mfc="none", label="SPH dp %g, by the probes' incident A" % dp)
    ax[1].plot(T, [math.degrees(r["roll_rao"]) for r in rows], "o", mfc="none", label="SPH, by the probes' A")
    if all("amplitude_at_body" in r for r in rows):
        ax[0].plot(T, [r["heave_rao_body"] for r in rows], "o", color="C1",
                   label="SPH dp %g, by the empty flume's A at the body" % dp)
        ax[1].plot(T, [math.degrees(r["roll_rao_body"]) for r in rows], "o", color="C1",
                   label="SPH, by the A at the body")
    ax[0].set_ylabel("heave / A")
    ax[1].set_ylabel("roll / A (deg/m)")
    ax[1].set_yscale("log")
    for a in ax:
        a.set_xlabel("wave period T (s)")
        a.grid(alpha=0.3)
        a.legend(fontsize=7)
    fig.tight_layout()
    tmp = path + ".tmp.png"
    fig.savefig(tmp, dpi=110)
    os.replace(tmp, path)


def main(argv=None):
    ap = argparse.ArgumentParser(prog="response_sph.py", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = ap.add_subparsers(dest="cmd", required=True)
    an = sub.add_parser("analyse")
    an.add_argument("out")
    an.add_argument("--periods", type=int, default=5, help="whole periods at the record's end fitted")
    an.add_argument("--empty", help="the same flume's run without the body (sweep --empty)")
    an.add_argument("--json")
    wn = sub.add_parser("windows")
    wn.add_argument("out")
    wn.add_argument("--every", type=float, default=5, help="wave periods per window")
    wn.add_argument("--body", help="the body (default: the scene's first free box)")
    wn.add_argument("--json")
    wn.add_argument("--plot", help="PNG of the body's sway and heave and the line tensions over the run")
    sw = sub.add_parser("sweep")
    sw.add_argument("--periods-list", required=True, help="wave periods 'T1,T2,...' (s)")
    sw.add_argument("--work", required=True)
    sw.add_argument("--scene", default=os.path.join(runner.SOURCE_DIR, "configs", "wave_response_box_2d.yaml"))
    sw.add_argument("--dp", type=float)
    sw.add_argument("--set", action="append")
    sw.add_argument("--binary")
    sw.add_argument("--threads", type=int, default=1)
    sw.add_argument("--periods", type=int, default=5, help="whole periods at each record's end fitted")
    sw.add_argument("--length", type=float, default=PERIODS, help="wave periods each run lasts")
    sw.add_argument("--empty", action="store_true",
                    help="also run each period's flume without the body (the wave at its x)")
    sw.add_argument("--reuse", action="store_true")
    sw.add_argument("--csv")
    sw.add_argument("--plot")
    sw.add_argument("--extra-b33", type=float, default=0.0,
                    help="the plot also shows linear heave with this much more damping (kg/m/s)")
    a = ap.parse_args(argv)
    if a.cmd == "analyse":
        r = analyse(a.out, a.periods, a.empty)
        print_result(r)
        if a.json:
            with open(a.json, "w") as f:
                json.dump(r, f, indent=1)
        return 0
    if a.cmd == "windows":
        w = windows(a.out, a.every, a.body)
        print_windows(w)
        if a.plot:
            plot_record(a.plot, a.out, a.body)
        if a.json:
            with open(a.json, "w") as f:
                json.dump(w, f, indent=1)
        return 0
    binary = runner.find_binary(a.binary)
    base = list(a.set or [])
    scene = read_scene(binary, a.scene, base, a.work)
    rows = []
    for T in [float(v) for v in a.periods_list.split(",")]:
        sets, info = period_sets(scene, T, a.dp, a.length)
        out = os.path.join(a.work, "T_%.3f" % T)
        print("T = %.3f s: L = %.4g m, flume %.3g m" % (T, info["wavelength"], info["flume"]),
              flush=True)
        runner.run_unless_done(binary, a.scene, out, base + sets, a.threads, a.reuse)
        empty = None
        if a.empty:
            empty = out + "_empty"
            runner.run_unless_done(binary, a.scene, empty, base + info["empty_sets"], a.threads,
                                   a.reuse)
        r = analyse(out, a.periods, empty)
        print_result(r)
        rows.append(r)
        if a.csv:
            write_csv(a.csv, rows)
    if a.plot:
        depth = scene["fluid"]["blocks"][0]["box"]["max"][-1] - scene["domain"]["tank"]["min"][-1]
        plot(a.plot, rows, scene, depth, a.extra_b33)
    return 0


if __name__ == "__main__":
    sys.exit(main())
