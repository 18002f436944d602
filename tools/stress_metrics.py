"""The figures of a stress-suite row, from a run's own outputs.

summary.json (status, message, `diagnostics`, particles), probes.csv and
bodies.csv give every column of the table and the item checks; nothing
here runs floatsph, so tests/tools/test_stress.py can test it on its own.
"""

import math
import re

G = 9.81


def read_csv(path):
    """{column: [floats]} of a floatsph CSV, or {} when there is none."""
    try:
        with open(path) as f:
            lines = [l.strip() for l in f if l.strip()]
    except OSError:
        return {}
    if not lines:
        return {}
    head = lines[0].split(",")
    cols = {h: [] for h in head}
    for line in lines[1:]:
        vals = line.split(",")
        for h, v in zip(head, vals):
            try:
                cols[h].append(float(v))
            except ValueError:
                cols[h].append(v)  # a name (bodies.csv's body column)
    return cols


def body_rows(bodies_csv, body):
    """bodies.csv's rows of one body (column lists), by its name."""
    if not bodies_csv:
        return {}
    keep = [i for i, b in enumerate(bodies_csv["body"]) if b == body]
    return {k: [v[i] for i in keep] for k, v in bodies_csv.items()}


WHERE = re.compile(r"at position \[([^\]]*)\]")
WHEN = re.compile(r"at t = ([-+0-9.eE]+) s")


def failure_place(message):
    """(time, 'x y z') named in a floatsph fault message, None where absent."""
    t = WHEN.search(message or "")
    w = WHERE.search(message or "")
    return (float(t.group(1)) if t else None,
            " ".join(w.group(1).split()) if w else None)


def inertia_2d(shape, mass):
    """Moment of inertia per metre about the centroid of a solid 2D section
    (circle: m r^2 / 2, box: m (a^2 + b^2) / 12); None for other shapes."""
    if shape.get("type") == "circle":
        return 0.5 * mass * shape["radius"] ** 2
    if shape.get("type") == "box":
        a, b = shape["size"][:2]
        return mass * (a * a + b * b) / 12.0
    return None


def body_energy(scene, bodies_csv, row_index):
    """Kinetic + potential energy (from the tank floor) of every free body at
    bodies.csv row `row_index` of each body; None when a body's rotation
    energy cannot be computed (a shape other than circle or box that turns)."""
    dim = scene["dimension"]
    up = "z"
    floor = scene["domain"]["tank"]["min"][-1]
    g = abs(scene.get("gravity", [0, -G])[-1])
    total = 0.0
    for body in scene.get("bodies", []):
        rows = body_rows(bodies_csv, body["name"])
        if not rows or not rows["t"]:
            return None
        m = body["mass"]
        i = row_index
        v2 = rows["vx"][i] ** 2 + rows["vy"][i] ** 2 + rows["vz"][i] ** 2
        e = 0.5 * m * v2 + m * g * (rows[up][i] - floor)
        if dim == 2:
            w = rows["wy"][i]
            if abs(w) > 0:
                inertia = inertia_2d(body["shape"], m)
                if inertia is None:
                    return None
                e += 0.5 * inertia * w * w
        else:
            w2 = rows["wx"][i] ** 2 + rows["wy"][i] ** 2 + rows["wz"][i] ** 2
            if w2 > 0:
                return None
        total += e
    return total


def is_closed(scene, summary):
    """Closed system: no body moved by a prescribed motion, no waves or
    damping zones, nothing removed by the outflow."""
    if scene.get("waves") or scene.get("damping_zones"):
        return False
    if any(b.get("motion", "free") == "prescribed" for b in scene.get("bodies", [])):
        return False
    return summary.get("particles", {}).get("removed", 0) == 0


def energy_drift(scene, summary, bodies_csv):
    """(E_end - E_start) / E_start of fluid plus bodies (potential energy
    from the tank floor), for a closed system; None otherwise."""
    if not is_closed(scene, summary):
        return None
    d = summary.get("diagnostics", {}).get("fluid_energy")
    if not d or not d.get("start"):
        return None
    e0, e1 = d["start"], d["end"]
    if scene.get("bodies"):
        b0 = body_energy(scene, bodies_csv, 0)
        b1 = body_energy(scene, bodies_csv, -1)
        if b0 is None or b1 is None:
            return None
        e0, e1 = e0 + b0, e1 + b1
    return (e1 - e0) / e0


def window(ts, vs, lo, hi):
    """The values of vs whose time is in [lo, hi]."""
    return [v for t, v in zip(ts, vs) if lo <= t <= hi]


def mean(xs):
    return sum(xs) / len(xs) if xs else float("nan")


# ------------------------------------------------------------ item checks
# Each returns (passed, text): the measured figure against its threshold.


def check_hydrostatic(row, res):
    """Pressure 2 h above the floor, averaged over the last 10 % of the run,
    within 1 % of rho0 g (H - z)."""
    p = res["probes"]
    if "p_bottom" not in p or not p["t"]:
        return False, "no pressure probe rows"
    T = p["t"][-1]
    got = mean(window(p["t"], p["p_bottom"], 0.9 * T, T))
    want = 1000.0 * G * (row.info["depth"] - row.info["probe_z"])
    err = (got - want) / want
    return abs(err) <= 0.01, "p 2h above floor %.1f Pa vs %.1f Pa (%+.2f %%, limit 1 %%)" % (
        got, want, 100 * err)


def check_rest(row, res):
    """rms fluid speed sqrt(2 KE / M) at the end <= 1e-3 sqrt(g H)."""
    p = res["probes"]
    if not p.get("ke"):
        return False, "no kinetic energy rows"
    rms = math.sqrt(max(0.0, 2 * p["ke"][-1] / p["mass"][-1]))
    lim = 1e-3 * math.sqrt(G * row.info["depth"])
    return rms <= lim, "rms speed %.2e m/s (limit %.2e)" % (rms, lim)


def check_equilibrium(row, res):
    """The box stays within 0.5 dp of its equilibrium (both axes), and does
    not creep: its mean height over the last 20 % of the run is within
    0.1 dp of that over 20-40 %."""
    b = body_rows(res["bodies"], row.scene["bodies"][0]["name"])
    if not b or not b["t"]:
        return False, "no body rows"
    dp = row.scene["fluid"]["dp"]
    dz = max(abs(z - row.info["z_eq"]) for z in b["z"])
    dx = max(abs(x - row.info["x_eq"]) for x in b["x"])
    T = b["t"][-1]
    creep = abs(mean(window(b["t"], b["z"], 0.8 * T, T)) -
                mean(window(b["t"], b["z"], 0.2 * T, 0.4 * T)))
    ok = dz <= 0.5 * dp and dx <= 0.5 * dp and creep <= 0.1 * dp
    return ok, "max |z - z_eq| %.2f dp, |x - x_eq| %.2f dp (limit 0.5), creep %.3f dp (limit 0.1)" \
        % (dz / dp, dx / dp, creep / dp)


# The outer layer of a body's shell lies dp/2 inside its surface with
# shell.placement: surface (coupling/body_shell.cpp), so the surface is dp/2
# beyond what summary.json's gaps measure from the shell particles. A
# lattice shell's outer nodes lie 0-1 dp inside (on the surface for a box
# on the lattice): its depth is taken as 0, so a lattice body's surface
# may be up to a dp beyond the figure, never short of it.
SHELL_DEPTH = {"surface": 0.5, "lattice": 0.0}


def shell_depth(scene):
    """The smallest outer-layer depth (in dp) of the scene's bodies, from the
    resolved scene (each body's shell.placement)."""
    depths = [SHELL_DEPTH.get(b.get("shell", {}).get("placement", "surface"), 0.0)
              for b in scene.get("bodies", [])]
    return min(depths) if depths else 0.0


def surface_gaps(diag, dp, depth=0.5):
    """(to a wall, to another body) between surfaces, in dp: the shell
    readings less one outer-layer depth (wall) or two (body-body); None
    where the run has no such figure."""
    w = diag.get("min_body_wall_gap")
    b = diag.get("min_body_body_gap")
    return (w["value"] / dp - depth if w else None,
            b["value"] / dp - 2 * depth if b else None)


def gaps_of(row, res):
    s = res["summary"]
    return surface_gaps(s.get("diagnostics", {}), row.scene["fluid"]["dp"],
                        shell_depth(s.get("scene") or row.scene))


def check_floor(row, res):
    """No body through the floor or a wall: its lowest surface point (the
    outer shell particles' smallest distance to the tank faces less their
    depth) >= -0.5 dp."""
    wall, _ = gaps_of(row, res)
    if wall is None:
        return False, "no body-wall gap"
    return wall >= -0.5, "lowest surface point %.2f dp from a wall (limit -0.5)" % wall


def check_no_leak(row, res):
    """No fluid particle more than dp/2 inside a body's true outline at any
    probe time."""
    d = res["summary"].get("diagnostics", {}).get("fluid_inside_bodies")
    if d is None:
        return False, "no count of fluid inside bodies"
    text = "fluid inside bodies: max %d (end %d)" % (d["max"], d["end"])
    deep = d.get("deepest")
    if deep:
        text += ", the deepest %.2f dp inside at t = %.3g s" % (deep["depth_dp"], deep["t"])
    # What coupling.exclude_fluid moved back out on the way (it keeps the
    # count above at 0; this says how porous the shell was).
    x = res["summary"].get("diagnostics", {}).get("fluid_excluded")
    if x and x.get("moves"):
        text += "; kept out: %d moves in %d steps" % (x["moves"], x["steps"])
        if x.get("deepest"):
            text += ", the deepest %.2f dp in at t = %.3g s" % (x["deepest"]["depth_dp"],
                                                              x["deepest"]["t"])
    return d["max"] == 0, text


def check_overlap(row, res):
    """Surfaces do not overlap by more than 0.5 dp (body-body), nor a body
    and a wall."""
    gaps = [g for g in gaps_of(row, res) if g is not None]
    if not gaps:
        return True, "no two solids within 2 h"
    m = min(gaps)
    return m >= -0.5, "smallest surface gap %.2f dp (limit -0.5)" % m


def check_removed(row, res):
    """Fluid that left is removed and counted: particles.removed > 0 and the
    fluid mass fell by exactly that share."""
    s = res["summary"]
    n = s.get("particles", {}).get("removed", 0)
    fluid = s.get("particles", {}).get("fluid", 0)
    dm = s.get("diagnostics", {}).get("fluid_mass", {}).get("relative_change")
    if dm is None or n == 0:
        return False, "removed %d" % n
    share = -n / float(n + fluid)
    return abs(dm - share) < 1e-9, "removed %d, mass change %.4f (count share %.4f)" % (
        n, dm, share)


def check_bounded(row, res):
    """Sloshing energy saturates: the kinetic energy's peak over the last
    quarter of the run is at most 1.25 times its peak over the third."""
    p = res["probes"]
    if not p.get("ke"):
        return False, "no kinetic energy rows"
    T = p["t"][-1]
    q3 = max(window(p["t"], p["ke"], 0.5 * T, 0.75 * T) or [0.0])
    q4 = max(window(p["t"], p["ke"], 0.75 * T, T) or [0.0])
    ratio = q4 / q3 if q3 > 0 else float("inf")
    return ratio <= 1.25, "KE peak last quarter / third quarter %.2f (limit 1.25)" % ratio


def check_rise_energy(row, res):
    """A buoyant circle's peak kinetic energy (1/2 m v^2 + 1/2 I w^2) is at
    most what its rise can release: (rho V - m) g (H + R - z0), its centre
    rising from z0 until it is clear of the surface H. Fluid and body are
    one closed system, so the body cannot take more than all of it; a
    partitioned update that feeds energy in (a spin-up, a growing
    oscillation) breaks it."""
    s = res["summary"]
    scene = s.get("scene", row.scene)
    bodies = scene.get("bodies", [])
    if len(bodies) != 1 or bodies[0]["shape"].get("type") != "circle":
        return False, "not one circle"
    b = bodies[0]
    rows = body_rows(res["bodies"], b["name"])
    if not rows or not rows.get("t"):
        return False, "no bodies.csv rows"
    R, m = b["shape"]["radius"], b["mass"]
    rho = scene["fluid"].get("density", 1000.0)
    g = abs(scene.get("gravity", [0, -G])[-1])
    top = max(blk["box"]["max"][-1] for blk in scene["fluid"]["blocks"])
    z0 = b["position"][-1]
    released = (rho * math.pi * R * R - m) * g * (top + R - z0)
    inertia = inertia_2d(b["shape"], m)
    peak, vmax, wmax = 0.0, 0.0, 0.0
    for i in range(len(rows["t"])):
        v2 = rows["vx"][i] ** 2 + rows["vz"][i] ** 2
        w = rows["wy"][i]
        peak = max(peak, 0.5 * m * v2 + 0.5 * inertia * w * w)
        vmax, wmax = max(vmax, math.sqrt(v2)), max(wmax, abs(w))
    return peak <= released, (
        "body's peak kinetic energy %.3g J/m of the %.3g its rise can release (largest speed "
        "%.2f m/s, |w| %.1f rad/s)" % (peak, released, vmax, wmax))


CHECKS = {
    "hydrostatic": check_hydrostatic,
    "rest": check_rest,
    "equilibrium": check_equilibrium,
    "floor": check_floor,
    "no_leak": check_no_leak,
    "overlap": check_overlap,
    "removed": check_removed,
    "bounded": check_bounded,
    "rise_energy": check_rise_energy,
}


def expected_fault_caught(res):
    """Item 8's runaway: exit 1, a message naming the particle and saying it
    was caught before the neighbour search."""
    m = res["summary"].get("message", "") or res.get("stderr", "")
    return res["rc"] == 1 and "fluid particle" in m and "before the neighbour search" in m


def evaluate(row, res):
    """The row's figures and verdict. res: rc (None on time-out), summary
    (dict, {} if unreadable), probes, bodies (read_csv dicts), stderr, wall
    and cpu (seconds of the run)."""
    s = res["summary"]
    diag = s.get("diagnostics", {})
    dp = row.scene["fluid"]["dp"]
    out = {"name": row.name, "item": row.item, "preset": row.preset}
    if res["rc"] is None:
        why = "killed at the wall-time limit (%d s)" % row.limit
    elif res["rc"] != 0:
        why = s.get("message") or res.get("stderr", "").strip().splitlines()[-1:] or "exit %d" % \
            res["rc"]
        if isinstance(why, list):
            why = why[0] if why else "exit %d" % res["rc"]
    else:
        why = ""
    out["survived"] = res["rc"] == 0 and s.get("status") == "ok"
    out["why"] = why
    t_fail, where = failure_place(why)
    out["t_fail"] = (s.get("sim_time") if t_fail is None else t_fail) if why else None
    out["where"] = where
    md = diag.get("max_density_deviation")
    out["max_drho"] = md["value"] if md else None
    fm = diag.get("fluid_mass")
    out["mass_change"] = fm["relative_change"] if fm else None
    out["energy_drift"] = energy_drift(s.get("scene", row.scene), s, res["bodies"]) \
        if s else None
    fi = diag.get("fluid_inside_bodies")
    has_bodies = bool(row.scene.get("bodies"))
    out["inside_end"] = fi["end"] if fi and has_bodies else None
    out["inside_max"] = fi["max"] if fi and has_bodies else None
    gaps = [g for g in gaps_of(row, res) if g is not None]
    out["min_gap_dp"] = min(gaps) if gaps else None
    out["removed"] = s.get("particles", {}).get("removed")
    out["wall"] = res["wall"]
    out["cpu"] = res.get("cpu")
    checks = []
    for name in row.checks:
        if not s:
            checks.append((name, False, "no summary.json"))
            continue
        ok, text = CHECKS[name](row, res)
        checks.append((name, ok, text))
    if row.expect_fault:
        ok = expected_fault_caught(res)
        checks.append(("caught", ok, "runaway caught at its step, named" if ok else
                       "runaway not caught as expected"))
        out["passed"] = ok
    else:
        out["passed"] = out["survived"] and all(c[1] for c in checks)
    out["checks"] = checks
    return out
