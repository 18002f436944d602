"""The scenes of the stress suite (issue #11's matrix, items 1-9).

Each row is a generated 2D or 3D scene (a dict that floatsph reads as
YAML), the checks that apply to it (the issue's thresholds) and where it
sits on a stability map. tools/stress.py runs them.
"""

import math

G = 9.81


class Row:
    """One run of the matrix.

    name: unique, also the scene's file name; item: the issue's item
    number; preset: modern or paper; scene: the scene dict; limit: wall
    seconds before the run is killed; checks: names of the item checks
    (stress_metrics.CHECKS); quick: part of --quick; expect_fault: the row
    passes when the run stops with exit 1 and a message naming the particle
    (item 8's runaway); map: (map name, x, y) for the stability maps;
    info: values the checks need (hydrostatic depth, equilibrium, ...).
    """

    def __init__(self, name, item, preset, scene, limit, checks=(), quick=False,
                 expect_fault=False, map_point=None, info=None):
        self.name, self.item, self.preset, self.scene = name, item, preset, scene
        self.limit, self.checks, self.quick = limit, tuple(checks), quick
        self.expect_fault, self.map_point, self.info = expect_fault, map_point, dict(info or {})


def r4(x):
    return round(float(x), 6)


def base(name, dim, end, dp, tank_max, blocks, preset, open_top=False, output=0.0,
         probe=0.0, sound_speed="auto", tank_min=None):
    """A scene with a tank from the origin, the preset, no particle snapshots
    except at the end (output_interval = end unless given)."""
    s = {
        "name": name,
        "dimension": dim,
        "time": {"end": r4(end), "output_interval": r4(output or end),
                 "probe_interval": r4(probe or end / 200)},
        "fluid": {"dp": dp, "sound_speed": sound_speed, "blocks": blocks},
        "domain": {"tank": {"min": tank_min or [0.0] * dim, "max": [r4(v) for v in tank_max],
                            "open_top": open_top}},
        "scheme": {"preset": preset},
        "output": {"particles": False},
        "probes": [{"name": "ke", "type": "kinetic_energy"}, {"name": "mass", "type": "mass"}],
    }
    return s


def layer(W, depth, dim=2, D=None):
    if dim == 2:
        return [{"box": {"min": [0.0, 0.0], "max": [r4(W), r4(depth)]}}]
    return [{"box": {"min": [0.0, 0.0, 0.0], "max": [r4(W), r4(D), r4(depth)]}}]


PRESETS = ("modern", "paper")


# --------------------------------------------------------------- item 1


def item1(preset):
    rows = []
    # 2D still water, 60 s, 20 particles deep: the settled pressure is
    # about 0.1 dp of head above hydrostatic (the cut kernel at the free
    # surface), +1.37 % at the probe 10 particles deep (dp 0.02), +0.65 %
    # at the same height 20 deep (docs/stability/FINDINGS.md, section 6).
    dp, W, H = 0.01, 0.4, 0.2
    h = 1.5 * dp if preset == "modern" else 1.30 * dp
    s = base("still_water_2d_60s_" + preset, 2, 60.0, dp, [W, 0.3], layer(W, H), preset,
             probe=0.1)
    s["probes"].append({"name": "p_bottom", "type": "pressure", "at": [r4(W / 2), r4(2 * h)]})
    rows.append(Row(s["name"], 1, preset, s, 600, ("hydrostatic", "rest"),
                    info={"depth": H, "probe_z": 2 * h}))
    # 3D still water, 20 s, 12 particles deep (6 deep, dp 0.04, read +3.6 %
    # with the probe's kernel spanning the whole depth).
    dp, W, H = 0.02, 0.24, 0.24
    h = 1.5 * dp if preset == "modern" else 1.3 * dp
    s = base("still_water_3d_20s_" + preset, 3, 20.0, dp, [W, W, 0.3], layer(W, H, 3, W),
             preset, probe=0.1)
    s["probes"].append({"name": "p_bottom", "type": "pressure",
                        "at": [r4(W / 2), r4(W / 2), r4(2 * h)]})
    rows.append(Row(s["name"], 1, preset, s, 1500, ("hydrostatic", "rest"),
                    info={"depth": H, "probe_z": 2 * h}))
    # A 2D box of density 500 at its equilibrium (draft half its height), 60 s.
    dp, W, H = 0.02, 0.6, 0.2
    bh = 0.08
    z_eq = H  # centre at the still-water line: draft bh/2 for density 500
    s = base("box_equilibrium_2d_60s_" + preset, 2, 60.0, dp, [W, 0.4], layer(W, H), preset,
             probe=0.1)
    s["bodies"] = [{"name": "box", "shape": {"type": "box", "size": [0.12, bh]},
                    "position": [r4(W / 2), r4(z_eq)], "density": 500, "motion": "free"}]
    rows.append(Row(s["name"], 1, preset, s, 600, ("equilibrium", "rest"),
                    info={"depth": H, "z_eq": z_eq, "x_eq": W / 2}))
    return rows


# --------------------------------------------------------------- item 2


def light_body(ratio, interval, force, preset):
    dp, R = 0.02, 0.06            # 6 particles across
    W, H = 0.6, 0.45              # 5 diameters wide
    zc = H - 2 * (2 * R)          # two diameters under the surface
    name = "light_%s_rb%03d_i%02d_%s" % (
        "pw" if force == "pairwise" else "pi", round(ratio * 100), interval, preset)
    s = base(name, 2, 0.4, dp, [W, 0.8], layer(W, H), preset, open_top=True, probe=0.002)
    s["coupling"] = {"interval_steps": interval, "force": force}
    s["bodies"] = [{"name": "cylinder", "shape": {"type": "circle", "radius": R},
                    "position": [r4(W / 2), r4(zc)], "density": r4(1000 * ratio),
                    "motion": "free"}]
    return Row(name, 2, preset, s, 240, ("no_leak", "rise_energy"),
               quick=preset == "modern" and force == "pairwise" and ratio == 0.25 and
               interval in (1, 10),
               map_point=("light_" + force, interval, ratio), info={"ratio": ratio})


def item2(preset):
    return [light_body(r, i, f, preset) for f in ("pairwise", "pressure_integration")
            for r in (0.5, 0.25, 0.1, 0.05) for i in (1, 5, 10, 20)]


# --------------------------------------------------------------- item 3


def entry(shape, density, speed, preset, quick=False):
    dp, W, H = 0.02, 0.8, 0.3
    if shape == "cylinder":
        R = 0.06
        geom = {"type": "circle", "radius": R}
        z0 = H + R + dp       # just above the surface
        label = "cyl%04d" % density
        extra = {"density": density}
    else:
        B, beta = 0.24, 30
        geom = {"type": "wedge", "breadth": B, "deadrise_deg": beta}
        z0 = H + dp           # keel just above the surface
        label = "wedge30"
        # density 1000 for a wedge section: mass = rho * B^2 tan(beta) / 4
        extra = {"density": 1000, "dofs": ["z"]}
    name = "entry_%s_v%02d_%s" % (label, speed, preset)
    end = 2.5 * (H + 0.1) / speed + 0.05
    s = base(name, 2, end, dp, [W, 0.6], layer(W, H), preset, open_top=True, probe=end / 400)
    body = {"name": "body", "shape": geom, "position": [r4(W / 2), r4(z0)], "motion": "free",
            "velocity": [0, -speed]}
    body.update(extra)
    s["bodies"] = [body]
    return Row(name, 3, preset, s, 300, ("floor", "no_leak"), quick=quick)


def item3(preset):
    rows = [entry("cylinder", d, v, preset, quick=preset == "modern" and d == 7800 and v == 6)
            for d in (1000, 2500, 7800) for v in (3, 6, 12)]
    rows += [entry("wedge", 1000, v, preset, quick=preset == "modern" and v == 6)
             for v in (6, 12)]
    return rows


# --------------------------------------------------------------- item 4


def item4(preset):
    """The study's forced exit (configs/paper/cylinder_exit_forced.yaml: R =
    0.25 m, centre 1 m under the surface of water 1.5 m deep, tank 4 m
    wide) at dp = 0.05 m, until the cylinder is 0.05 m clear of the still
    surface."""
    rows = []
    dp, R, W, H = 0.05, 0.25, 4.0, 1.5
    for v in (1, 2, 4):
        name = "exit_v%d_%s" % (v, preset)
        zc = 0.5
        end = (H - zc + R + 0.05) / v
        s = base(name, 2, end, dp, [W, 3.0], layer(W, H), preset, open_top=True,
                 probe=end / 200)
        s["bodies"] = [{"name": "cylinder", "shape": {"type": "circle", "radius": R},
                        "position": [r4(W / 2), r4(zc)], "density": 1000,
                        "motion": "prescribed", "velocity": [0, v]}]
        s["probes"] += [{"name": "eta_%03d" % round(100 * x), "type": "elevation", "x": r4(x)}
                        for x in (W / 2, W / 2 + 0.5, W / 2 + 1.0)]
        rows.append(Row(name, 4, preset, s, 600, (), quick=preset == "modern" and v == 4))
    return rows


# --------------------------------------------------------------- item 5


def cfl_c0(cfl, ratio, preset):
    """A dam break (column 0.3 x 0.3 m in a 0.9 m tank): the largest speed is
    taken as the fall speed sqrt(2 g H) of the column top."""
    dp, Hc = 0.015, 0.3
    vmax = math.sqrt(2 * G * Hc)
    name = "cfl%02d_c%02d_%s" % (round(cfl * 100), ratio, preset)
    s = base(name, 2, 0.8, dp, [0.9, 0.45], [{"box": {"min": [0.0, 0.0], "max": [0.3, Hc]}}],
             preset, sound_speed=r4(ratio * vmax))
    s["scheme"]["cfl"] = cfl
    return Row(name, 5, preset, s, 240, (),
               quick=preset == "modern" and cfl == 0.2 and ratio == 10,
               map_point=("cfl_c0", ratio, cfl))


def item5(preset):
    return [cfl_c0(c, k, preset) for c in (0.1, 0.2, 0.3, 0.4, 0.5) for k in (5, 10, 20)]


# --------------------------------------------------------------- item 6


def item6(preset):
    rows = []
    W, H = 0.6, 0.3
    for n in (6, 8, 12):
        dp = 0.02
        R = n * dp / 2
        name = "res_cyl%02d_%s" % (n, preset)
        s = base(name, 2, 0.5, dp, [W, 0.6], layer(W, H), preset, open_top=True, probe=0.0025)
        s["bodies"] = [{"name": "cylinder", "shape": {"type": "circle", "radius": r4(R)},
                        "position": [W / 2, r4(H + R + dp)], "density": 1500, "motion": "free",
                        "velocity": [0, -2]}]
        rows.append(Row(name, 6, preset, s, 240, ("floor", "no_leak")))
    dp = 0.02
    name = "res_plate_%s" % preset
    s = base(name, 2, 0.5, dp, [W, 0.6], layer(W, H), preset, open_top=True, probe=0.0025)
    s["bodies"] = [{"name": "plate", "shape": {"type": "box", "size": [0.2, dp]},
                    "position": [W / 2, r4(H + dp)], "density": 2000, "motion": "free",
                    "velocity": [0, -2], "dofs": ["z"]}]
    rows.append(Row(name, 6, preset, s, 240, ("floor", "no_leak")))
    name = "res_wedge10_%s" % preset
    s = base(name, 2, 0.3, dp, [W, 0.6], layer(W, H), preset, open_top=True, probe=0.0015)
    s["bodies"] = [{"name": "wedge", "shape": {"type": "wedge", "breadth": 0.3,
                                               "deadrise_deg": 10},
                    "position": [W / 2, r4(H + dp)], "density": 1500, "motion": "free",
                    "velocity": [0, -3], "dofs": ["z"]}]
    rows.append(Row(name, 6, preset, s, 240, ("floor", "no_leak")))
    return rows


# --------------------------------------------------------------- item 7


def item7(preset):
    rows = []
    dp, W, H = 0.02, 0.6, 0.25
    name = "contact_drop_%s" % preset
    s = base(name, 2, 1.0, dp, [W, 0.5], layer(W, H), preset, open_top=True, probe=0.005)
    s["bodies"] = [{"name": "box", "shape": {"type": "box", "size": [0.12, 0.08]},
                    "position": [W / 2, r4(H + 0.06)], "density": 2500, "motion": "free"}]
    rows.append(Row(name, 7, preset, s, 240, ("floor", "no_leak", "overlap"),
                    quick=preset == "modern"))
    name = "contact_stack_%s" % preset
    s = base(name, 2, 1.0, dp, [W, 0.5], layer(W, H), preset, open_top=True, probe=0.005)
    s["bodies"] = [{"name": "lower", "shape": {"type": "box", "size": [0.16, 0.08]},
                    "position": [W / 2, r4(0.04 + dp / 2)], "density": 2500, "motion": "free"},
                   {"name": "upper", "shape": {"type": "box", "size": [0.12, 0.08]},
                    "position": [W / 2, r4(0.12 + dp)], "density": 2500, "motion": "free"}]
    rows.append(Row(name, 7, preset, s, 240, ("floor", "no_leak", "overlap")))
    name = "contact_wall_%s" % preset
    s = base(name, 2, 0.6, dp, [W, 0.5], layer(W, H), preset, open_top=True, probe=0.003)
    s["bodies"] = [{"name": "box", "shape": {"type": "box", "size": [0.1, 0.1]},
                    "position": [0.2, r4(H)], "density": 800, "motion": "free",
                    "velocity": [-3, 0]}]
    rows.append(Row(name, 7, preset, s, 240, ("floor", "no_leak", "overlap")))
    return rows


# --------------------------------------------------------------- item 8


def item8(preset):
    rows = []
    dp = 0.02
    name = "escape_jet_%s" % preset
    s = base(name, 2, 1.0, dp, [0.4, 0.3], [
        {"box": {"min": [0.0, 0.0], "max": [0.4, 0.1]}},
        {"box": {"min": [0.1, 0.12], "max": [0.3, 0.2]}, "velocity": [1.5, 6.0]}],
        preset, open_top=True)
    rows.append(Row(name, 8, preset, s, 240, ("removed",), quick=preset == "modern"))
    name = "escape_runaway_%s" % preset
    s = base(name, 2, 0.05, dp, [0.4, 0.3], [
        {"box": {"min": [0.0, 0.0], "max": [0.4, 0.1]}},
        {"box": {"min": [0.2, 0.2], "max": [0.2 + dp, 0.2 + dp]}, "velocity": [0, 1e12]}],
        preset, sound_speed=20)
    rows.append(Row(name, 8, preset, s, 60, (), quick=preset == "modern", expect_fault=True))
    return rows


# --------------------------------------------------------------- item 9


def item9(preset):
    """A piston at the left end of a 0.6 m tank moved at the first sloshing
    period T1 = 2 pi / sqrt(g k tanh(k h)), k = pi / L, for 20 s."""
    dp, L, h = 0.015, 0.6, 0.15
    k = math.pi / L
    T1 = 2 * math.pi / math.sqrt(G * k * math.tanh(k * h))
    wall = 0.03
    name = "slosh_resonance_%s" % preset
    s = base(name, 2, 20.0, dp, [L + wall, 0.4], [
        {"box": {"min": [wall, 0.0], "max": [L + wall, h]}}], preset, probe=0.02)
    s["bodies"] = [{"name": "piston", "shape": {"type": "box", "size": [wall, 0.4]},
                    "position": [wall / 2, 0.2], "density": 1000, "motion": "prescribed",
                    "prescribed": {"type": "sinusoid", "amplitude": [0.004, 0],
                                   "period": r4(T1)}}]
    s["probes"].append({"name": "eta_right", "type": "elevation", "x": r4(L + wall - dp)})
    return [Row(name, 9, preset, s, 600, ("bounded",), info={"period": T1})]


def all_rows():
    """Every row; the short ones first, so that a matrix stopped early has
    most of its rows (the report orders them by item)."""
    rows = []
    for item in (item2, item5, item8, item3, item7, item6, item4, item9, item1):
        for p in PRESETS:
            rows += item(p)
    return rows
