"""The study's cases: resolution levels, metrics and plots.

Each analysis returns a list of metric rows (dicts with keys metric,
reference, ours, error, target, met, note) and writes CSV series and PNG
plots into the case folder."""
import math
import os

import numpy as np
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from . import potential_flow, runner, slamming_theory, vtu  # noqa: E402

RHO = 1000.0
G = 9.81

# dp per level. study = the study's dp; fine = half of it; coarse = what
# keeps the whole suite under ~15 minutes of wall time on 2 cores.
CASES = {
    "wedge_30_forced": dict(kind="wedge_forced", beta=30, coarse=0.01, study=0.0025),
    "wedge_45_forced": dict(kind="wedge_forced", beta=45, coarse=0.01, study=0.0025),
    "wedge_60_forced": dict(kind="wedge_forced", beta=60, coarse=0.01, study=0.0025),
    "wedge_30_free_fall": dict(kind="wedge_free_fall", beta=30, coarse=0.01, study=0.01),
    "cylinder_entry_500": dict(kind="cylinder_entry", rho_b=500, coarse=0.0085, study=0.0065),
    "cylinder_entry_1000": dict(kind="cylinder_entry", rho_b=1000, coarse=0.0085, study=0.0065),
    "cylinder_exit_forced": dict(kind="cylinder_exit", coarse=0.04, study=0.02),
    "cylinder_buoyant_rise": dict(kind="buoyant", coarse=0.05, study=0.0175),
    # Waves (scenes in configs/, not configs/paper): the piston flume's heights
    # and zone reflection (windows as tests/integration/wave_flume_test.cpp),
    # the forced-heave box against the BEM. `paper` runs them with the study's
    # scheme (the scenes state `modern`).
    "wave_flume_piston": dict(kind="wave_flume", scene="wave_flume_2d.yaml", coarse=0.025,
                              study=0.0125, generation=(4.5, 7.0), reflection=(7.0, 9.0),
                              pair=("eta_2L", "eta_2L_b"), time_end=9.0),
    "radiation_box": dict(kind="radiation", scene="radiation_box_2d.yaml", coarse=0.025,
                          study=0.01),
}

# The study's scheme on a scene that states the `modern` preset.
PAPER_SCHEME = ["scheme.preset=paper", "coupling.force=pressure_integration",
                "coupling.interval_steps=10"]


def scene_path(case):
    """The case's scene: configs/paper/CASE.yaml, or the `scene` under configs/."""
    c = CASES[case]
    if "scene" in c:
        return os.path.join(runner.SOURCE_DIR, "configs", c["scene"])
    return os.path.join(runner.CONFIG_DIR, case + ".yaml")


def case_sets(case, variant):
    """--set overrides a case adds to a variant's: the study's scheme for the
    `paper` variants of a scene that states `modern`, and the case's end time."""
    c = CASES[case]
    sets = []
    if "scene" in c and variant.startswith("paper"):
        sets += PAPER_SCHEME
    if "time_end" in c:
        sets.append("time.end=%g" % c["time_end"])
    return sets


def dp_for(case, level):
    c = CASES[case]
    if level == "fine":
        return 0.5 * c["study"]
    return c[level]


def row(metric, reference, ours, error, target, met, note=""):
    return dict(metric=metric, reference=reference, ours=ours, error=error, target=target,
                met=met, note=note)


def _fmt(v, p=4):
    if v is None:
        return "n/a"
    if isinstance(v, str):
        return v
    if not np.isfinite(v):
        return "nan"
    return "%.*g" % (p, v)


def _body(out_dir):
    b = runner.read_bodies(out_dir)
    if not b:
        return None
    return next(iter(b.values()))


def _scene(summary):
    return summary["scene"]


def _surface_level(scene):
    return max(bl["box"]["max"][-1] for bl in scene["fluid"]["blocks"] if "box" in bl)


def _crossing_time(t, y, level):
    """First time y(t) goes below level (linear interpolation)."""
    below = np.nonzero(y <= level)[0]
    if len(below) == 0:
        return float("nan")
    k = below[0]
    if k == 0:
        return t[0]
    return t[k - 1] + (y[k - 1] - level) / (y[k - 1] - y[k]) * (t[k] - t[k - 1])


def _save(fig, path):
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


# ---------------------------------------------------------------- wedges
def _wedge_geometry(scene):
    body = scene["bodies"][0]
    shp = body["shape"]
    com_local = np.array(body["center_of_mass"], dtype=float)  # keel at the shape origin
    return shp["breadth"], shp["deadrise_deg"], com_local[-1]


# Penetration window (m) over which the forced wedges' coefficients are
# averaged: every deadrise is self-similar there and Wagner's c stays below
# the half-breadth (0.3 m) for 30 deg up to h = 0.11 m. The runs end at 0.05 s
# (h = 0.1 m).
WEDGE_WINDOW = (0.05, 0.09)


def face_pressure_profile(d, keel_z, beta, dp):
    """Fluid pressure along the wetted faces of a wedge from one snapshot
    (vtu.read_vtu's dict): fluid within 2.5 dp of the faces, binned by |x| in
    bins of dp, smoothed over three bins. Returns (|x| bin centres, pressure)."""
    pts, kind, p = d["points"], d["kind"], d["pressure"]
    x, z = pts[:, 0], pts[:, 2]
    dist = (z - (keel_z + np.abs(x) * math.tan(beta))) * math.cos(beta)  # < 0 below the face
    m = (kind == 0) & (dist > -2.5 * dp) & (dist < 0.5 * dp)
    ax = np.abs(x[m])
    nb = max(3, int(np.ceil(ax.max() / dp)) + 1) if m.any() else 3
    bins = np.minimum((ax / dp).astype(int), nb - 1)
    total = np.bincount(bins, weights=p[m], minlength=nb)
    count = np.bincount(bins, minlength=nb)
    prof = np.where(count > 0, total / np.maximum(count, 1), 0.0)
    return (np.arange(nb) + 0.5) * dp, np.convolve(prof, np.ones(3) / 3.0, "same")


def spray_root(path, keel_z, beta, dp):
    """Wetted half-width c of a wedge from one snapshot: the |x| of the peak
    of the face pressure (the spray root sits just above the pressure peak;
    the jet beyond it carries almost no pressure)."""
    xs, prof = face_pressure_profile(vtu.read_vtu(path), keel_z, beta, dp)
    return float(xs[int(np.argmax(prof))])


def analyse_wedge_forced(case, out_dir, summary, dp):
    scene = _scene(summary)
    b, beta_deg, keel_off = _wedge_geometry(scene)
    beta = math.radians(beta_deg)
    cot = 1.0 / math.tan(beta)
    zs = _surface_level(scene)
    d = _body(out_dir)
    t, z, fz = d["t"], d["z"], d["fz"]
    V = abs(scene["bodies"][0]["velocity"][-1])
    keel = z - keel_off
    t0 = _crossing_time(t, keel, zs)
    h = zs - keel
    h_chine = 0.5 * b / (0.5 * math.pi * cot)
    cW = 0.5 * math.pi * h * cot
    with np.errstate(divide="ignore", invalid="ignore"):
        fn = fz / (RHO * V * V * h)          # F/(rho V^2 h)
        cs = fz / (0.5 * RHO * V * V * 2 * cW)  # Cs with Wagner's c
    runner.write_csv(os.path.join(out_dir, "series.csv"),
                     ["t", "t_from_contact", "penetration_h", "c_wagner", "Fz", "F_over_rhoV2h", "Cs_wagner_c"],
                     [t, t - t0, h, cW, fz, fn, cs])
    lo, hi = WEDGE_WINDOW
    lo = max(lo, 6 * dp)
    hi = min(hi, 0.8 * h_chine)
    sel = (h >= lo) & (h <= hi)
    fn_W, fn_vK = (math.pi ** 3 / 4) * cot ** 2, math.pi * cot ** 2
    cs_W, cs_vK = (math.pi ** 2 / 2) * cot, math.pi * cot
    rows = []
    if sel.sum() < 3:
        rows.append(row("Cs, self-similar range", cs_W, None, None,
                        "vK..Wagner, within 15% of Wagner", None,
                        "too few samples with %.3g <= h <= %.3g m" % (lo, hi)))
        return rows
    fn_m = float(np.mean(fn[sel]))
    spread = float(np.std(fn[sel]) / fn_m) if fn_m else float("nan")
    # Spray root from the snapshots inside the window
    roots = []
    for ts, path in vtu.snapshots(out_dir):
        hk = float(np.interp(ts, t, h))
        if lo <= hk <= hi:
            c = spray_root(path, zs - hk, beta, dp)
            roots.append((ts, hk, c))
    c_over_h = float(np.mean([c / hk for _, hk, c in roots])) if roots else float("nan")
    cs_m = float(np.mean(cs[sel]))  # with Wagner's c, as the theory defines it
    cs_measured_c = fn_m / c_over_h if roots else float("nan")
    err_W = cs_m / cs_W - 1
    between = fn_vK <= fn_m <= fn_W
    rows.append(row("Cs = F/(rho V^2 c), c = Wagner's (pi/2) h cot(beta), mean over h in [%.3g, %.3g] m" % (lo, hi),
                    "Wagner %.4g (von Karman: pi cot(beta) = %.4g with its own c, 2 cot(beta) = %.4g with Wagner c)" % (cs_W, cs_vK, 2 * cot), cs_m, err_W,
                    "none (reported: Wagner's flat-plate c overstates the wetted width; the target is the "
                    "MLM row)", None,
                    "F/(rho V^2 h) = %.4g is %s von Karman's pi cot^2 = %.4g and Wagner's (pi^3/4) cot^2 = %.4g; "
                    "std/mean over the window %.2f" % (fn_m, "between" if between else "NOT between", fn_vK, fn_W, spread)))
    fn_mlm = slamming_theory.mlm(beta)
    # Issue 11's targets, restated from the study-cases evidence: the force
    # against the modified Logvinovich model, 5 % at 30 deg, 10 % at 45 and 60.
    mlm_tol = 5 if beta_deg <= 30 else 10
    rows.append(row("F/(rho V^2 h) against the modified Logvinovich model, same window",
                    "MLM (Korobkin 2004) %.4g; Wagner %.4g; von Karman %.4g" % (fn_mlm, fn_W, fn_vK),
                    fn_m, fn_m / fn_mlm - 1, "|err| <= %d%%" % mlm_tol, bool(abs(fn_m / fn_mlm - 1) <= mlm_tol / 100),
                    "MLM keeps Wagner's c but takes the full Bernoulli pressure on the real face, "
                    "integrated to where it falls to zero; gravity-free, like Wagner"))
    # MLM is gravity-free; the runs are not. The hydrostatic force on the
    # wedge's part below still water, rho g h^2 cot(beta), is about 2, 4.5
    # and 10 % of the force over the window at 30, 45 and 60 deg (V = 2 m/s).
    g = abs(scene.get("gravity", [0, -9.81])[-1])
    fn_dyn = float(np.mean(fn[sel] - g * h[sel] * cot / (V * V)))
    rows.append(row("the same less the still-water buoyancy rho g h^2 cot(beta), against MLM",
                    "MLM (Korobkin 2004) %.4g" % fn_mlm, fn_dyn, fn_dyn / fn_mlm - 1,
                    "none (reported: the dynamic part; gravity also lowers the pile-up, so this is "
                    "not a gravity-free run)", None,
                    "buoyancy over the window: %.3g of rho V^2 h on average" % float(np.mean(g * h[sel] * cot / (V * V)))))
    rows.append(row("spray-root half-width c/h (peak of the face pressure), same window",
                    "Wagner (pi/2) cot(beta) = %.4g; von Karman cot(beta) = %.4g" % (0.5 * math.pi * cot, cot),
                    c_over_h, c_over_h / (0.5 * math.pi * cot) - 1, "none (reported)", None,
                    "error against Wagner; %d snapshots, c resolved to one dp; Cs with this c = %s. The pressure "
                    "peak marks the spray root at small deadrise; from about 45 deg the face pressure peaks near "
                    "the keel and this c is too small" % (len(roots), _fmt(cs_measured_c))))
    _spray_root_plot(case, out_dir, roots, cot, h_chine)
    # Plots
    fig, ax = plt.subplots(1, 2, figsize=(10, 4))
    m = h > 0
    ax[0].plot(h[m] / h_chine, cs[m], label="floatsph (Wagner c)")
    ax[0].axhline(cs_W, color="k", ls="--", label="Wagner (pi^2/2) cot b")
    ax[0].axhline(cs_vK, color="gray", ls=":", label="von Karman pi cot b")
    if np.isfinite(cs_m):
        ax[0].axhline(cs_m, color="tab:red", lw=0.8, label="floatsph mean (Wagner c)")
    ax[0].axvspan(lo / h_chine, hi / h_chine, color="y", alpha=0.2, label="averaging range")
    ax[0].set_ylim(0, max(2.5 * cs_W, 1.5 * float(np.nan_to_num(cs_m))))
    ax[0].set_xlabel("h / h_chine")
    ax[0].set_ylabel("Cs")
    ax[0].legend(fontsize=7)
    ax[1].plot(t - t0, fz, label="floatsph")
    tt = np.clip(t - t0, 0, None)
    ax[1].plot(tt, fn_W * RHO * V * V * V * tt, "k--", label="Wagner (pi^3/4) cot^2 b rho V^3 t")
    ax[1].plot(tt, fn_vK * RHO * V * V * V * tt, color="gray", ls=":", label="von Karman")
    ax[1].plot(tt, fn_mlm * RHO * V * V * V * tt, color="tab:green", ls="-.", label="MLM (Korobkin 2004)")
    ax[1].set_xlabel("t from contact (s)")
    ax[1].set_ylabel("F (N/m)")
    ax[1].legend(fontsize=7)
    fig.suptitle("%s, dp = %g m" % (case, dp))
    _save(fig, os.path.join(out_dir, "force_cs.png"))
    _self_similar_plot(case, out_dir, t0, V, zs, dp)
    return rows


def _spray_root_plot(case, out_dir, roots, cot, h_chine):
    if not roots:
        return
    runner.write_csv(os.path.join(out_dir, "spray_root.csv"), ["t", "penetration_h", "c_measured"],
                     [np.array([r[0] for r in roots]), np.array([r[1] for r in roots]),
                      np.array([r[2] for r in roots])])
    fig, ax = plt.subplots(figsize=(5, 4))
    hh = np.array([r[1] for r in roots])
    ax.plot(hh, [r[2] for r in roots], "o", label="floatsph (pressure peak)")
    hl = np.linspace(0, hh.max() * 1.1, 20)
    ax.plot(hl, 0.5 * math.pi * hl * cot, "k--", label="Wagner (pi/2) h cot b")
    ax.plot(hl, hl * cot, color="gray", ls=":", label="von Karman h cot b")
    ax.set_xlabel("penetration h (m)")
    ax.set_ylabel("wetted half-width c (m)")
    ax.set_title(case, fontsize=9)
    ax.legend(fontsize=7)
    _save(fig, os.path.join(out_dir, "spray_root.png"))


def _self_similar_plot(case, out_dir, t0, V, zs, dp):
    snaps = [s for s in vtu.snapshots(out_dir) if s[0] - t0 > 0]
    if not snaps:
        return
    fig, ax = plt.subplots(figsize=(6, 4))
    for ts, path in snaps[-5:]:
        try:
            d = vtu.read_vtu(path)
        except Exception:  # noqa: BLE001
            continue
        pts, kind = d["points"], d["kind"]
        fl = kind == 0
        x, z = pts[fl, 0], pts[fl, 2]
        s = V * (ts - t0)
        # free surface: highest fluid particle in bins of x
        bins = np.arange(x.min(), x.max() + dp, dp)
        idx = np.digitize(x, bins)
        top = np.full(len(bins) + 1, np.nan)
        for k in np.unique(idx):
            top[k] = z[idx == k].max()
        xc = np.concatenate([[bins[0] - dp], bins]) + 0.5 * dp
        ok = np.isfinite(top) & (np.abs(xc) < 8 * s)
        ax.plot(xc[ok] / s, (top[ok] - zs) / s, ".", ms=2, label="t = %.4f s" % (ts - t0))
    ax.set_xlabel("x / (V t)")
    ax.set_ylabel("(z - z_surface) / (V t)")
    ax.set_title("%s: free surface in self-similar coordinates" % case)
    ax.legend(fontsize=7)
    _save(fig, os.path.join(out_dir, "self_similar_surface.png"))


def analyse_wedge_free_fall(case, out_dir, summary, dp):
    scene = _scene(summary)
    b, beta_deg, keel_off = _wedge_geometry(scene)
    beta = math.radians(beta_deg)
    cot = 1.0 / math.tan(beta)
    zs = _surface_level(scene)
    M = scene["bodies"][0]["mass"]
    V0 = abs(scene["bodies"][0]["velocity"][-1])
    d = _body(out_dir)
    t, z, vz, fz = d["t"], d["z"], d["vz"], d["fz"]
    keel = z - keel_off
    t0 = _crossing_time(t, keel, zs)
    h = np.clip(zs - keel, 0, None)
    V = -vz
    cW = np.minimum(0.5 * math.pi * h * cot, 0.5 * b)
    cK = np.minimum(h * cot, 0.5 * b)
    tc = np.clip(t - t0, 0, None)
    # velocity at contact (the fall from the start to contact is not "impact")
    Vc = float(np.interp(t0, t, V))
    VW = (M * Vc + M * G * tc) / (M + 0.5 * math.pi * RHO * cW ** 2)
    VK = (M * Vc + M * G * tc) / (M + 0.5 * math.pi * RHO * cK ** 2)
    # Newton on the body: F = M dvz/dt + M g
    dvdt = np.gradient(vz, t)
    f_newton = M * dvdt + M * G
    runner.write_csv(os.path.join(out_dir, "series.csv"),
                     ["t", "t_from_contact", "penetration_h", "V_down", "V_bound_wagner", "V_bound_vonkarman",
                      "Fz", "M_dvz_dt_plus_Mg"],
                     [t, t - t0, h, V, VW, VK, fz, f_newton])
    rows = []
    wet = (t > t0) & (0.5 * math.pi * h * cot < 0.5 * b)
    tol = 0.005 * V0
    inside = (V[wet] >= VW[wet] - tol) & (V[wet] <= VK[wet] + tol)
    frac = float(inside.mean()) if wet.any() else float("nan")
    worst = float(np.max(np.maximum(VW[wet] - V[wet], V[wet] - VK[wet]))) if wet.any() else float("nan")
    rows.append(row("velocity between the momentum bounds (until Wagner's c reaches the chine)",
                    "V_Wagner <= V <= V_vonKarman", "%.0f%% of %d samples" % (100 * frac, int(wet.sum())),
                    worst, "100% (tolerance 0.5% of V0)", bool(frac == 1.0),
                    "error = largest excursion outside the bounds (m/s, negative = inside)"))
    # Impulse form of Newton's law over the wetted time (robust to the
    # step-wise velocity of the coupling interval)
    after = t >= t0
    if after.sum() > 3:
        ta, fa = t[after], fz[after]
        imp_fluid = float(np.trapz(fa - M * G, ta))
        imp_body = float(M * (vz[after][-1] - vz[after][0]))
        err = (imp_fluid - imp_body) / abs(imp_body) if imp_body else float("nan")
        rows.append(row("impulse of (F - M g) vs M dV of the body, contact to end",
                        imp_body, imp_fluid, err, "|err| <= 2%", bool(abs(err) <= 0.02),
                        "fluid force from bodies.csv against the body's own velocity change (N s/m)"))
    # keel pressure from the fixed probes on the keel line
    pr = runner.read_probes(out_dir)
    pW0 = 0.5 * RHO * V0 ** 2 * math.pi * cot
    keel_probes = sorted(k for k in pr if k.startswith("keel_p_"))
    peaks = []
    keel_at_probe_times = np.interp(pr["t"], t, keel)
    for k in keel_probes:
        depth = int(k.split("_")[-1]) / 1000.0
        if depth < 2 * dp:
            continue  # the first contact is a water-hammer, not Wagner
        # Only while the probe is in the water under the keel: once the keel
        # has passed, the probe sits inside the wedge and its Shepard average
        # is over whatever water is within a kernel of it (at c0 = 130 m/s,
        # water on the deck read 2.1 MPa), not a keel pressure.
        wet = (zs - depth) <= keel_at_probe_times + 0.5 * dp
        if wet.any():
            peaks.append((depth, float(np.nanmax(pr[k][wet]))))
    if peaks:
        pmax = max(p for _, p in peaks)
        err = pmax / pW0 - 1
        rows.append(row("peak keel pressure (fixed probes on the keel line, depth >= 2 dp)",
                        pW0, pmax, err, "|err| <= 15%", bool(abs(err) <= 0.15),
                        "probes cannot ride on the body: each fixed probe reads the keel pressure as the keel "
                        "passes it, counted until the keel is 0.5 dp below the probe; max over %d probes"
                        % len(peaks)))
        fig, ax = plt.subplots(figsize=(6, 4))
        for k in keel_probes:
            ax.plot(pr["t"] - t0, pr[k] / 1e3, lw=0.8, label=k)
        ax.axhline(pW0 / 1e3, color="k", ls="--", label="Wagner keel 0.5 rho V0^2 pi cot b")
        ax.set_xlabel("t from contact (s)")
        ax.set_ylabel("p (kPa)")
        ax.legend(fontsize=5, ncol=2)
        _save(fig, os.path.join(out_dir, "keel_pressure.png"))
    else:
        rows.append(row("peak keel pressure", pW0, None, None, "|err| <= 15%", None, "no keel probes deep enough"))
    # jet speed and shell pressure from snapshots
    vmax, pshell = [], []
    for ts, path in vtu.snapshots(out_dir):
        try:
            dd = vtu.read_vtu(path)
        except Exception:  # noqa: BLE001
            continue
        fl = dd["kind"] == 0
        sp = np.linalg.norm(dd["velocity"][fl], axis=1)
        vmax.append((ts - t0, float(sp.max())))
        bd = dd["kind"] == 2
        if bd.any():
            pshell.append((ts - t0, float(dd["pressure"][bd].max())))
    if vmax:
        j = max(v for tt_, v in vmax if tt_ > 0) if any(tt_ > 0 for tt_, _ in vmax) else float("nan")
        rows.append(row("largest fluid (jet) speed in the snapshots", "study 15.8 / 17.1 m/s", j, None,
                        "none (reported)", None, "snapshot interval %s s" % scene["time"]["output_interval"]))
    if pshell:
        rows.append(row("largest shell-particle pressure in the snapshots (after contact)",
                        pW0, max(p for tt_, p in pshell if tt_ > 0) if any(tt_ > 0 for tt_, _ in pshell) else None,
                        None, "none (cross-check)", None, "the shell particles' own (DBC or Adami) pressure, not a probe"))
    rows += _free_fall_pressure_fields(case, out_dir, dp, t, keel, h, t0, b, beta)
    fig, ax = plt.subplots(1, 2, figsize=(10, 4))
    ax[0].plot(t - t0, V, label="floatsph")
    ax[0].plot(t - t0, VW, "k--", label="momentum, Wagner c")
    ax[0].plot(t - t0, VK, color="gray", ls=":", label="momentum, von Karman c")
    ax[0].set_xlabel("t from contact (s)")
    ax[0].set_ylabel("V down (m/s)")
    ax[0].legend(fontsize=7)
    ax[1].plot(t - t0, fz, label="fluid force (bodies.csv)")
    ax[1].plot(t - t0, f_newton, lw=0.7, label="M dV/dt + M g (body)")
    ax[1].set_xlabel("t from contact (s)")
    ax[1].set_ylabel("Fz (N/m)")
    ax[1].legend(fontsize=7)
    fig.suptitle("%s, dp = %g m" % (case, dp))
    _save(fig, os.path.join(out_dir, "velocity_force.png"))
    return rows


def _free_fall_pressure_fields(case, out_dir, dp, t, keel, h, t0, b, beta):
    """The fluid pressure at two moments of the drop: while the wetted
    half-width is well inside the breadth (Wagner's c = b/4) and when Wagner's
    c reaches the chine. The study shows two such fields with peaks of about
    100 and 70 kPa; its exact times are not at hand, so these two are defined
    by the flow. The peak is that of the face pressure profile (fluid within
    2.5 dp of the faces, binned and smoothed over 3 dp), not of one particle."""
    snaps = vtu.snapshots(out_dir)
    cW = 0.5 * math.pi * h / math.tan(beta)
    wanted = []
    for label, frac in (("Wagner c = b/4", 0.25), ("Wagner c = b/2 (chine)", 0.5)):
        reach = np.nonzero((t > t0) & (cW >= frac * b))[0]
        if len(reach) and snaps:
            tw = float(t[reach[0]])
            wanted.append((label, min(snaps, key=lambda sn: abs(sn[0] - tw))))
    if not wanted:
        return []
    rows = []
    fig, axs = plt.subplots(2, len(wanted), figsize=(5.5 * len(wanted), 7))
    axs = np.asarray(axs).reshape(2, -1)
    for k, (label, (ts, path)) in enumerate(wanted):
        kz = float(np.interp(ts, t, keel))
        d = vtu.read_vtu(path)
        xs, prof = face_pressure_profile(d, kz, beta, dp)
        peak = float(prof.max())
        rows.append(row("peak face pressure, %s (t - t0 = %.4f s)" % (label, ts - t0),
                        "study: about 100 and 70 kPa at its two times", peak, None, "none (reported)", None,
                        "face profile over 3 dp bins; field and profile in pressure_fields.png"))
        pts, kind, pres = d["points"], d["kind"], d["pressure"]
        box = (np.abs(pts[:, 0]) < 0.8 * b) & (pts[:, 2] > kz - 0.15)
        fl, sh = box & (kind == 0), box & (kind == 2)
        ax = axs[0, k]
        sc = ax.scatter(pts[fl, 0], pts[fl, 2], c=pres[fl] / 1e3, s=1.5, cmap="viridis", vmin=0,
                        vmax=max(1.0, 1.5 * peak / 1e3))
        ax.scatter(pts[sh, 0], pts[sh, 2], s=1.0, c="k")
        ax.set_aspect("equal")
        ax.set_title("%s, t - t0 = %.4f s" % (label, ts - t0), fontsize=8)
        fig.colorbar(sc, ax=ax, label="p (kPa)")
        ax = axs[1, k]
        ax.plot(xs, prof / 1e3, label="face pressure (3 dp bins)")
        ax.axhline(0.5 * RHO * math.pi / math.tan(beta) * float(np.interp(ts, t, -np.gradient(keel, t))) ** 2 / 1e3,
                   color="k", ls="--", label="Wagner keel 0.5 rho V^2 pi cot b, V now")
        ax.set_xlabel("|x| (m)")
        ax.set_ylabel("p (kPa)")
        ax.set_title("peak %.0f kPa" % (peak / 1e3), fontsize=8)
        ax.legend(fontsize=7)
    fig.suptitle("%s, pressure, dp = %g m" % (case, dp))
    _save(fig, os.path.join(out_dir, "pressure_fields.png"))
    return rows


# ---------------------------------------------------------------- cylinders
def rms_against(points, curve_t, curve_y):
    """RMS of curve - points at the points' times (linear interpolation,
    points outside the curve's time range left out). Returns (rms, n)."""
    m = (points[:, 0] >= curve_t[0]) & (points[:, 0] <= curve_t[-1])
    if not m.any():
        return float("nan"), 0
    y = np.interp(points[m, 0], curve_t, curve_y)
    return float(np.sqrt(np.mean((y - points[m, 1]) ** 2))), int(m.sum())


def analyse_cylinder_entry(case, out_dir, summary, dp):
    scene = _scene(summary)
    rho_b = CASES[case]["rho_b"]
    R = scene["bodies"][0]["shape"]["radius"]
    D = 2 * R
    zs = _surface_level(scene)
    d = _body(out_dir)
    t, z = d["t"], d["z"]
    low = z - R
    t0 = _crossing_time(t, low, zs)
    T = (t - t0) * math.sqrt(G / D)
    P = (zs - low) / D
    runner.write_csv(os.path.join(out_dir, "series.csv"), ["t", "T_sqrt_g_over_D", "penetration_over_D"], [t, T, P])
    ref = os.path.join(runner.REFERENCE_DIR, "cylinder_entry")
    exp = runner.read_two_columns(os.path.join(ref, "rho%d_experimental.csv" % rho_b))
    sph = runner.read_two_columns(os.path.join(ref, "rho%d_SPH.csv" % rho_b))
    bem = runner.read_two_columns(os.path.join(ref, "rho%d_BEM.csv" % rho_b))
    m = T >= 0
    # The whole series, so the experiment's first point (T = 0) is scored
    # like delta+-SPH's: our curve passes P = 0 at T = 0 by the definition
    # of t0 (the interpolated crossing), between the samples around it.
    ours, n_ours = rms_against(exp, T, P)
    pub, n_pub = rms_against(exp, sph[:, 0], sph[:, 1])
    bem_rms, _ = rms_against(exp, bem[:, 0], bem[:, 1])
    rows = [row("RMS penetration error vs experiment, (y0-y)/D", "delta+-SPH %.4f (%d pts); BEM %.4f" % (pub, n_pub, bem_rms),
                ours, ours - pub, "ours <= delta+-SPH's", bool(ours <= pub),
                "%d of %d experimental points inside our time range; same interpolation code for both" % (n_ours, len(exp)))]
    # Newton's bound: no hydrodynamic force pushes the body down, so its
    # penetration cannot exceed free fall from the entry speed V0,
    # (V0 t + g t^2 / 2) / D. An experimental point above it cannot be
    # matched by any model that starts at V0 (0.01 D allowed for digitising).
    v0 = abs(float(np.interp(t0, t, d["vz"])))
    # Against delta+-SPH's curve over the part of it we cover: whether we
    # solve the same single-phase model, apart from the experiment.
    cover = (sph[:, 0] > 0) & (sph[:, 0] <= T[-1])
    vs_pub = float(np.sqrt(np.mean((np.interp(sph[cover, 0], T, P) - sph[cover, 1]) ** 2))) if cover.any() else float("nan")
    rows.append(row("RMS penetration difference from delta+-SPH's curve (Sun et al., D/dx = 200)", "0", vs_pub, vs_pub,
                    "none (reported)", None, "%d of its points, T up to %.2f" % (int(cover.sum()), float(sph[cover, 0].max()) if cover.any() else 0)))
    bound = lambda TT: (v0 * TT / math.sqrt(G / D) + 0.5 * G * (TT / math.sqrt(G / D)) ** 2) / D
    possible = exp[:, 1] <= bound(exp[:, 0]) + 0.01
    if not possible.all():
        ours_p, n_p = rms_against(exp[possible], T, P)
        pub_p, _ = rms_against(exp[possible], sph[:, 0], sph[:, 1])
        rows.append(row("RMS penetration error vs the experimental points below the free-fall bound",
                        "delta+-SPH %.4f (%d pts)" % (pub_p, n_p), ours_p, ours_p - pub_p, "none (reported)", None,
                        "%d of %d experimental points lie above free fall from V0 = %.3f m/s at their times "
                        "(T = %s), which no model starting at V0 can reach" % (
                            int((~possible).sum()), len(exp), v0, ", ".join("%.3f" % x for x in exp[~possible, 0]))))
    if rho_b >= 1000:
        lowest = float(np.min(low))
        rows.append(row("lowest point above the tank bottom (must not pass through)", ">= -0.5 dp",
                        lowest, None, ">= -%.4g m" % (0.5 * dp), bool(lowest >= -0.5 * dp), "m"))
    fig, ax = plt.subplots(figsize=(6, 4))
    ax.plot(T[m], P[m], label="floatsph dp = %g m (D/dp = %.0f)" % (dp, D / dp))
    ax.plot(exp[:, 0], exp[:, 1], "ko", label="experiment (Greenhow & Lin)")
    ax.plot(sph[:, 0], sph[:, 1], "r--", label="delta+-SPH (Sun et al.)")
    ax.plot(bem[:, 0], bem[:, 1], "g:", label="BEM")
    ax.set_xlabel("t sqrt(g/D)")
    ax.set_ylabel("(y0 - y)/D")
    ax.set_xlim(0, max(2.1, float(exp[:, 0].max()) + 0.1))
    ax.legend(fontsize=7)
    ax.set_title(case)
    _save(fig, os.path.join(out_dir, "penetration.png"))
    _surface_snapshots(case, out_dir, t0, R, dp,
                       [0.005, 0.030, 0.085, 0.120] if rho_b == 500 else [0.015, 0.110, 0.200, 0.450])
    return rows


def _surface_snapshots(case, out_dir, t0, R, dp, times):
    snaps = vtu.snapshots(out_dir)
    if not snaps:
        return
    fig, axs = plt.subplots(1, len(times), figsize=(3.2 * len(times), 3.2))
    for ax, want in zip(axs, times):
        ts, path = min(snaps, key=lambda s: abs(s[0] - t0 - want))
        try:
            d = vtu.read_vtu(path)
        except Exception:  # noqa: BLE001
            continue
        p, k = d["points"], d["kind"]
        for kk, c in ((0, "tab:blue"), (2, "k")):
            s = k == kk
            ax.scatter(p[s, 0], p[s, 2], s=0.3, c=c)
        ax.set_xlim(-4 * R, 4 * R)
        ax.set_aspect("equal")
        ax.set_title("t - t0 = %.3f s" % (ts - t0), fontsize=8)
    _save(fig, os.path.join(out_dir, "snapshots.png"))


def analyse_buoyant(case, out_dir, summary, dp):
    scene = _scene(summary)
    body = scene["bodies"][0]
    R = body["shape"]["radius"]
    rho_b = body["density"]
    a_ref = G * (RHO - rho_b) / (RHO + rho_b)
    d = _body(out_dir)
    t, z, vz = d["t"], d["z"], d["vz"]
    rows = []
    fits = {}
    for tend in (0.05, 0.1):
        m = t <= tend + 1e-12
        if m.sum() >= 4:
            c = np.polyfit(t[m], z[m], 2)
            fits[tend] = 2 * c[0]
    a = fits.get(0.1, float("nan"))
    err = a / a_ref - 1
    rows.append(row("initial acceleration (quadratic fit of z(t), 0-0.1 s)", a_ref, a, err,
                    "none (reported: the deep-water value; the target is the tank's potential flow)", None,
                    "fit over 0-0.05 s: %s m/s^2" % _fmt(fits.get(0.05))))
    # The same start-up in the scene's own tank: the bottom close below the
    # cylinder adds added mass (potential flow, boundary elements).
    tank = scene["domain"]["tank"]
    top = _surface_level(scene)
    ca = {s: potential_flow.added_mass_coefficient(R, body["position"][:2], tank["min"][:2],
                                                    [tank["max"][0], top], s) for s in ("free", "lid")}
    a_tank = potential_flow.initial_acceleration(G, RHO, rho_b, ca["free"])
    a_lid = potential_flow.initial_acceleration(G, RHO, rho_b, ca["lid"])
    rows.append(row("initial acceleration against potential flow in this tank (surface phi = 0)",
                    a_tank, a, a / a_tank - 1, "|err| <= 3%", bool(abs(a / a_tank - 1) <= 0.03),
                    "added mass %.4f rho pi R^2 (%.4f with a rigid lid: a = %.3f m/s^2); the deep-water "
                    "reference is %.1f %% above the tank's" % (ca["free"], ca["lid"], a_lid,
                                                             100 * (a_ref / a_tank - 1))))
    # draft
    pr = runner.read_probes(out_dir)
    A = (rho_b / RHO) * math.pi * R * R
    lo_, hi_ = 0.0, 2 * R
    for _ in range(60):
        mid = 0.5 * (lo_ + hi_)
        seg = R * R * math.acos((R - mid) / R) - (R - mid) * math.sqrt(2 * R * mid - mid * mid)
        lo_, hi_ = (mid, hi_) if seg < A else (lo_, mid)
    draft_ref = lo_
    last = t >= t[-1] - 0.5
    if "eta_m050" in pr and "eta_p050" in pr:
        level = 0.5 * (np.interp(t, pr["t"], pr["eta_m050"]) + np.interp(t, pr["t"], pr["eta_p050"]))
    else:
        level = np.full_like(t, _surface_level(scene))
    draft = level - (z - R)
    dm = float(np.mean(draft[last]))
    settled = float(np.std(vz[last])) < 0.02
    rows.append(row("floating draft, mean over the last 0.5 s", draft_ref, dm, dm / draft_ref - 1,
                    "none (reported)", None,
                    ("settled" if settled else "NOT settled (std of vz %.3f m/s): the run is too short for a rest draft" % float(np.std(vz[last])))))
    rows.append(row("largest centre height above still water", "none", float(np.max(z) - _surface_level(scene)),
                    None, "none (reported)", None, "m"))
    runner.write_csv(os.path.join(out_dir, "series.csv"), ["t", "z", "vz", "draft"], [t, z, vz, draft])
    fig, ax = plt.subplots(1, 2, figsize=(10, 4))
    ax[0].plot(t, z, label="floatsph")
    tt = t[t <= 0.4]
    ax[0].plot(tt, z[0] + 0.5 * a_ref * tt ** 2, "k--", label="z0 + a t^2/2, a = 5.886")
    ax[0].axhline(_surface_level(scene) - R + draft_ref, color="gray", ls=":", label="rest position (draft)")
    ax[0].set_xlabel("t (s)")
    ax[0].set_ylabel("z centre (m)")
    ax[0].legend(fontsize=7)
    ax[1].plot(t, vz, label="floatsph")
    ax[1].plot(tt, a_ref * tt, "k--", label="a t")
    ax[1].set_xlabel("t (s)")
    ax[1].set_ylabel("vz (m/s)")
    ax[1].legend(fontsize=7)
    fig.suptitle("%s, dp = %g m" % (case, dp))
    _save(fig, os.path.join(out_dir, "trajectory.png"))
    return rows


def analyse_cylinder_exit(case, out_dir, summary, dp):
    scene = _scene(summary)
    body = scene["bodies"][0]
    R = body["shape"]["radius"]
    D = 2 * R
    U = abs(body["velocity"][-1])
    zs = _surface_level(scene)
    d = _body(out_dir)
    pr = runner.read_probes(out_dir)
    eta = {}
    for k, v in pr.items():
        if k.startswith("eta_"):
            s = k[4:]
            x = (-1 if s[0] == "m" else 1) * int(s[1:]) / 100.0
            eta[x] = v
    xs = sorted(eta)
    tp = pr["t"]
    zc = np.interp(tp, d["t"], d["z"])
    top = zc + R
    layer = eta.get(0.0, np.full_like(tp, np.nan)) - top
    # symmetry
    pairs = [x for x in xs if x > 0 and -x in eta]
    asym = np.array([[eta[x][i] - eta[-x][i] for x in pairs] for i in range(len(tp))]) if pairs else np.zeros((len(tp), 0))
    # Scored until the top stands 0.3 D above the still-water level: later
    # the layer breaks up and falls off the body, and the splash is chaotic.
    t_scored = (zs + 0.3 * D - (body["position"][-1] + R)) / U
    early = tp <= t_scored + 1e-9
    a_early = asym[early] if asym.size else asym
    max_asym = float(np.nanmax(np.abs(a_early))) if a_early.size else float("nan")
    rms_asym = float(np.sqrt(np.nanmean(a_early ** 2))) if a_early.size else float("nan")
    max_asym_all = float(np.nanmax(np.abs(asym))) if asym.size else float("nan")
    runner.write_csv(os.path.join(out_dir, "series.csv"), ["t", "z_centre", "cylinder_top", "eta_x0", "layer_over_top"],
                     [tp, zc, top, eta.get(0.0, np.full_like(tp, np.nan)), layer])
    runner.write_csv(os.path.join(out_dir, "surface_profiles.csv"), ["t"] + ["x=%g" % x for x in xs],
                     [tp] + [eta[x] for x in xs])
    rows = [row("free-surface left-right asymmetry, max |eta(x) - eta(-x)| / D, until the top is 0.3 D "
                "above still water (t = %.3g s)" % t_scored,
                "0 (symmetric)", max_asym / D, max_asym / D, "none (no public data)", None,
                "RMS %.3g D over %d pairs; over the whole run (splash included) max %.3g D"
                % (rms_asym / D, len(pairs), max_asym_all / D)),
            ]
    t_top = (zs - (body["position"][-1] + R)) / U
    wet = layer > 0
    rows.append(row("water layer over the cylinder at t_top - 0.1 s (top 0.1 m below still water)", "none",
                    float(np.interp(t_top - 0.1, tp, layer)) if tp[-1] >= t_top - 0.1 else None,
                    None, "none (reported)", None,
                    "layer = eta(x=0) - top; the layer vanishes (eta at x=0 falls below the top) at t = %s s"
                    % (_fmt(float(tp[wet][-1])) if wet.any() else "n/a")))
    fig, ax = plt.subplots(1, 2, figsize=(10, 4))
    ax[0].plot(tp, layer, label="eta(0) - top of cylinder")
    ax[0].axvline(t_top, color="gray", ls=":", label="top at still-water level")
    ax[0].set_xlabel("t (s)")
    ax[0].set_ylabel("water layer (m)")
    ax[0].legend(fontsize=7)
    for want in (0.4, 0.6, 0.4 + t_top * U / D, 0.6 + t_top * U / D):
        tw = want * D / U
        i = int(np.argmin(np.abs(tp - tw)))
        ax[1].plot(xs, [eta[x][i] for x in xs], "o-", ms=3, label="U t/D = %.2f" % (tp[i] * U / D))
    ax[1].set_xlabel("x (m)")
    ax[1].set_ylabel("eta (m)")
    ax[1].legend(fontsize=7)
    fig.suptitle("%s, dp = %g m (U t/D from the start; +%.1f = from the top reaching the surface)"
                 % (case, dp, t_top * U / D), fontsize=9)
    _save(fig, os.path.join(out_dir, "layer_profiles.png"))
    return rows


# ------------------------------------------------------------------ waves
# In wave_cases.py, imported when used (it imports tools/radiation_sph.py).
def analyse_wave_flume(case, out_dir, summary, dp):
    from . import wave_cases
    return wave_cases.analyse_wave_flume(case, out_dir, summary, dp, CASES[case])


def analyse_radiation(case, out_dir, summary, dp):
    from . import wave_cases
    return wave_cases.analyse_radiation(case, out_dir, summary, dp, CASES[case])


ANALYSES = {
    "wedge_forced": analyse_wedge_forced,
    "wedge_free_fall": analyse_wedge_free_fall,
    "cylinder_entry": analyse_cylinder_entry,
    "buoyant": analyse_buoyant,
    "cylinder_exit": analyse_cylinder_exit,
    "wave_flume": analyse_wave_flume,
    "radiation": analyse_radiation,
}


def analyse(case, out_dir, summary, dp):
    return ANALYSES[CASES[case]["kind"]](case, out_dir, summary, dp)


# The error convergence.py tracks per case kind: (metric prefix, field).
# Cylinder entry: our RMS against the experiment (the row's "error" is the
# difference to the published delta+-SPH RMS); free-fall wedge: the peak keel
# pressure against Wagner; the others: the first scored row's error.
PRIMARY = {
    "cylinder_entry": ("RMS penetration error vs experiment", "ours"),
    # The forced wedges' target is MLM (Wagner's Cs is reported, not scored).
    "wedge_forced": ("F/(rho V^2 h) against the modified Logvinovich", "error"),
    "wedge_free_fall": ("peak keel pressure", "error"),
}


def published_difference(case, rows):
    """RMS difference from the published numerical curve (delta+-SPH), where a case has one."""
    for r in rows:
        if r["metric"].startswith("RMS penetration difference from delta+-SPH"):
            return r["ours"]
    return float("nan")


def primary_error(case, rows):
    """The number convergence.py reports as this case's error."""
    prefix, field = PRIMARY.get(CASES[case]["kind"], ("", "error"))
    for r in rows:
        v = r.get(field)
        if r["metric"].startswith(prefix) and isinstance(v, float) and np.isfinite(v):
            return v
    return float("nan")
