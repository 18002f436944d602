"""The wave cases of tools/validate.py: the piston flume's wave heights and
the damping zone's reflection (configs/wave_flume_2d.yaml), and the forced
heave of the rectangular section against the boundary-element solution
(configs/radiation_box_2d.yaml). Each returns metric rows like cases.py's
and writes series.csv and a PNG plot with the reference laid over."""
import csv
import math
import os
import sys

import numpy as np
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from . import runner  # noqa: E402
from .cases import row as _row  # noqa: E402
from . import wave_analysis as wa  # noqa: E402

TOOLS = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
if TOOLS not in sys.path:
    sys.path.insert(0, TOOLS)
import radiation_sph  # noqa: E402  (tools/radiation_sph.py)


def _write_series(path, columns):
    names = list(columns)
    tmp = path + ".tmp"
    with open(tmp, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(names)
        for i in range(len(columns[names[0]])):
            w.writerow(["%.8g" % columns[n][i] for n in names])
    os.replace(tmp, path)


def _save(fig, path):
    fig.tight_layout()
    tmp = path + ".tmp.png"
    fig.savefig(tmp, dpi=110)
    plt.close(fig)
    os.replace(tmp, path)


def analyse_wave_flume(case, out_dir, summary, dp, params):
    """Heights at 1 and 2 wavelengths over params['generation'] (after the
    ramp's end has passed, before anything comes back), the incident height
    and the zone's reflection coefficient from the pair at 2 L over
    params['reflection'] (the zone's reflection back at the pair)."""
    waves = summary["waves"]
    H, T, k = waves["height"], waves["period"], waves["wavenumber"]
    omega = 2 * math.pi / T
    probes = runner.read_probes(out_dir)
    xs = {p["name"]: p["x"] for p in summary["scene"]["probes"] if p["type"] == "elevation"}
    g0, g1 = params["generation"]
    r0, r1 = params["reflection"]
    rows = []
    for name, n in (("eta_1L", 1), ("eta_2L", 2)):
        _, c = wa.first_harmonic(probes["t"], probes[name], omega, g0, g1)
        h1 = 2 * abs(c)
        err = h1 / H - 1
        rows.append(_row("first-harmonic height at %d L, %g-%g s (m)" % (n, g0, g1), H, h1, err,
                         "within 5 %", abs(err) <= 0.05))
    a, b = params["pair"]
    _, c1 = wa.first_harmonic(probes["t"], probes[a], omega, r0, r1)
    _, c2 = wa.first_harmonic(probes["t"], probes[b], omega, r0, r1)
    inc, ref = wa.separate(c1, c2, k, xs[b] - xs[a])
    err = 2 * inc / H - 1
    rows.append(_row("incident height at 2 L (Goda & Suzuki), %g-%g s (m)" % (r0, r1), H, 2 * inc,
                     err, "within 5 %", abs(err) <= 0.05,
                     "the wave loses 3-4 % per wavelength (README, Wave flumes: measurements)"))
    kr = ref / inc
    rows.append(_row("reflection coefficient of the damping zone", "<= 0.10", kr, None, "<= 0.10",
                     kr <= 0.10))
    t = np.asarray(probes["t"])
    _write_series(os.path.join(out_dir, "series.csv"),
                  {"t": t, "eta_1L": probes["eta_1L"], "eta_2L": probes["eta_2L"]})
    fig, ax = plt.subplots(2, 1, figsize=(8, 5), sharex=True)
    level = waves["depth"] + summary["scene"]["domain"]["tank"]["min"][-1]
    for axi, name in zip(ax, ("eta_1L", "eta_2L")):
        axi.plot(t, np.asarray(probes[name]) - level, lw=0.8, label="floatsph")
        for s in (-1, 1):
            axi.axhline(s * H / 2, color="k", ls="--", lw=0.8,
                        label="target ±H/2" if s == 1 else None)
        axi.axvspan(g0, g1, color="0.9", zorder=0)
        axi.axvspan(r0, r1, color="0.8", zorder=0)
        axi.set_ylabel("%s elevation (m)" % name)
    ax[0].legend(fontsize=7)
    ax[1].set_xlabel("t (s); shaded: the generation and reflection windows")
    fig.suptitle("%s, dp = %g m: H = %g m, T = %g s, kh = %.2f" % (case, dp, H, T, k * waves["depth"]),
                 fontsize=9)
    _save(fig, os.path.join(out_dir, "wave_records.png"))
    return rows


def analyse_radiation(case, out_dir, summary, dp, params):
    """a33 and b33 of the forced heave against the BEM, the mean force against
    the static buoyancy (tools/radiation_sph.py's fit)."""
    r = radiation_sph.analyse(out_dir)
    rows = []
    for name, key in (("added mass a33 (kg/m)", "a33"), ("damping b33 (kg/m/s)", "b33")):
        err = r[key + "_error"]
        rows.append(_row("%s against the BEM, omega sqrt(B/2g) = %.2f" % (name, r["xi"]),
                         r[key + "_bem"], r[key], err, "within 10 %", abs(err) <= 0.10,
                         "the sharp corners add damping (README, Radiation and response)"
                         if key == "b33" else ""))
    err = r["mean_force_error"]
    rows.append(_row("mean heave force against rho g A (N/m)", r["static_buoyancy"], r["mean_force"],
                     err, "within 3 %", abs(err) <= 0.03))
    rec = runner.read_bodies(out_dir)[radiation_sph.forced_body(summary["scene"])[1]["name"]]
    t, z, fz = rec["t"], rec["z"] - r["rest_z"], rec["fz"]
    _write_series(os.path.join(out_dir, "series.csv"), {"t": t, "heave": z, "fz": fz})
    # The force linear theory gives for the body's own motion: -(c33 z + a33 z'' + b33 z').
    omega = r["omega"]
    zc = np.asarray(z)
    zdot = np.gradient(zc, t)
    zddot = np.gradient(zdot, t)
    g = -summary["scene"]["gravity"][-1]
    rho = summary["scene"]["fluid"]["density"]
    c33 = rho * g * r["beam"]
    theory = r["static_buoyancy"] - (c33 * zc + r["a33_bem"] * zddot + r["b33_bem"] * zdot)
    fig, ax = plt.subplots(figsize=(8, 3.5))
    ax.plot(t, fz, lw=0.8, label="floatsph fz")
    ax.plot(t, theory, "k--", lw=0.8, label="linear theory (BEM a33, b33) on the same motion")
    ax.axvspan(*r["window"], color="0.9", zorder=0)
    ax.set_xlabel("t (s); shaded: the fitted periods")
    ax.set_ylabel("heave force (N/m)")
    ax.legend(fontsize=7)
    ax.set_title("%s, dp = %g m, omega = %.2f rad/s" % (case, dp, omega), fontsize=9)
    _save(fig, os.path.join(out_dir, "heave_force.png"))
    return rows
