"""Checks of the stress suite's figures and verdicts (tools/stress_metrics.py)
on hand-made run outputs, and of the scene matrix (tools/stress_scenes.py):
no floatsph run."""
import math
import os
import sys
import tempfile
import unittest

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "tools"))
import stress  # noqa: E402
import stress_metrics as sm  # noqa: E402
import stress_scenes  # noqa: E402


def row_of(name):
    return next(r for r in stress_scenes.all_rows() if r.name == name)


def summary(status="ok", message="", diag=None, removed=0, fluid=100, scene=None):
    return {"status": status, "message": message, "sim_time": 1.0,
            "particles": {"fluid": fluid, "removed": removed},
            "diagnostics": diag or {}, "scene": scene or {}}


def result(s, rc=0, probes=None, bodies=None):
    return {"rc": rc, "summary": s, "stderr": "", "probes": probes or {},
            "bodies": bodies or {}, "wall": 1.5}


class Parsing(unittest.TestCase):
    def test_failure_place(self):
        m = ("unstable at t = 0.312 s (step 4410, dt = 1e-05 s): fluid particle 77 has a "
             "density out of the range [0.5, 2] rho0 at position [0.3 0 0.21] (x y z), ...")
        self.assertEqual(sm.failure_place(m), (0.312, "0.3 0 0.21"))
        self.assertEqual(sm.failure_place("stopped at time.max_steps"), (None, None))

    def test_csv_keeps_names(self):
        with tempfile.TemporaryDirectory() as d:
            p = os.path.join(d, "bodies.csv")
            with open(p, "w") as f:
                f.write("t,body,z\n0,a,1.5\n0,b,2\n0.1,a,1.25\n")
            c = sm.read_csv(p)
            self.assertEqual(sm.body_rows(c, "a")["z"], [1.5, 1.25])
            self.assertEqual(sm.read_csv(os.path.join(d, "none.csv")), {})


class Energy(unittest.TestCase):
    scene = {"dimension": 2, "gravity": [0, -10.0], "domain": {"tank": {"min": [0, 0.5]}},
             "bodies": [{"name": "c", "mass": 2.0, "motion": "free",
                         "shape": {"type": "circle", "radius": 0.1}}]}

    def bodies(self, z1, vz1, wy1):
        z = [1.5, z1]
        return {"t": [0, 1], "body": ["c", "c"], "x": [0, 0], "z": z, "vx": [0, 0],
                "vy": [0, 0], "vz": [0, vz1], "wx": [0, 0], "wy": [0, wy1], "wz": [0, 0]}

    def test_closed_system_drift(self):
        # Body: start 2 10 (1.5 - 0.5) = 20 J; end 2 10 0.5 + 0.5 2 3^2
        # + 0.5 (0.5 2 0.01) 4^2 = 10 + 9 + 0.08 = 19.08 J. Fluid 100 -> 99.
        s = summary(diag={"fluid_energy": {"start": 100.0, "end": 99.0}})
        drift = sm.energy_drift(self.scene, s, self.bodies(1.0, -3.0, 4.0))
        self.assertAlmostEqual(drift, (99 + 19.08 - 120) / 120, places=12)

    def test_open_systems_have_none(self):
        s = summary(diag={"fluid_energy": {"start": 100.0, "end": 99.0}}, removed=3)
        self.assertIsNone(sm.energy_drift(self.scene, s, self.bodies(1.0, 0, 0)))
        moved = dict(self.scene, bodies=[dict(self.scene["bodies"][0], motion="prescribed")])
        s = summary(diag={"fluid_energy": {"start": 100.0, "end": 99.0}})
        self.assertIsNone(sm.energy_drift(moved, s, self.bodies(1.0, 0, 0)))
        wedge = dict(self.scene, bodies=[dict(self.scene["bodies"][0], shape={"type": "wedge"})])
        self.assertIsNone(sm.energy_drift(wedge, s, self.bodies(1.0, 0, 2.0)))


class Checks(unittest.TestCase):
    def test_hydrostatic_uses_the_last_tenth(self):
        row = row_of("still_water_2d_60s_modern")
        want = 1000 * 9.81 * (row.info["depth"] - row.info["probe_z"])
        t = [i * 1.0 for i in range(101)]
        # 5 % low until t = 89, then 0.5 % high: passes (the mean of the last 10 %).
        p = [want * (0.95 if ti < 90 else 1.005) for ti in t]
        ok, text = sm.check_hydrostatic(row, result(summary(), probes={"t": t, "p_bottom": p}))
        self.assertTrue(ok, text)
        p = [want * 1.012 for _ in t]
        ok, text = sm.check_hydrostatic(row, result(summary(), probes={"t": t, "p_bottom": p}))
        self.assertFalse(ok)
        self.assertIn("+1.20 %", text)

    def test_rest_speed(self):
        row = row_of("still_water_2d_60s_modern")
        lim = 1e-3 * math.sqrt(9.81 * 0.2)
        # rms = sqrt(2 KE / M): KE = 0.5 M v^2 with v just under / over the limit.
        for v, expect in ((0.9 * lim, True), (1.1 * lim, False)):
            probes = {"t": [0, 1], "ke": [0, 0.5 * 40 * v * v], "mass": [40, 40]}
            self.assertEqual(sm.check_rest(row, result(summary(), probes=probes))[0], expect)

    def test_equilibrium_catches_creep(self):
        row = row_of("box_equilibrium_2d_60s_modern")
        dp = row.scene["fluid"]["dp"]
        t = [i * 0.5 for i in range(121)]
        still = {"t": t, "body": ["box"] * len(t), "x": [row.info["x_eq"]] * len(t),
                 "z": [row.info["z_eq"] + 0.05 * dp] * len(t)}
        self.assertTrue(sm.check_equilibrium(row, result(summary(), bodies=still))[0])
        # A slow sinking by 0.4 dp over the run: inside 0.5 dp, but a creep
        # of about 0.2 dp between the windows.
        creep = dict(still, z=[row.info["z_eq"] - 0.4 * dp * ti / 60 for ti in t])
        ok, text = sm.check_equilibrium(row, result(summary(), bodies=creep))
        self.assertFalse(ok, text)
        self.assertIn("creep 0.2", text)

    def test_floor_overlap_and_leak(self):
        row = row_of("contact_stack_modern")
        dp = row.scene["fluid"]["dp"]
        # Shell readings: the outer layer dp/2 inside each surface. The wall
        # reading 0.1 dp: surface 0.4 dp through the floor; the body reading
        # 0.4 dp: surfaces overlapping by 0.6 dp.
        diag = {"min_body_wall_gap": {"value": 0.1 * dp, "t": 0.2},
                "min_body_body_gap": {"value": 0.4 * dp, "t": 0.3},
                "fluid_inside_bodies": {"end": 0, "max": 2}}
        res = result(summary(diag=diag))
        self.assertTrue(sm.check_floor(row, res)[0])
        self.assertFalse(sm.check_overlap(row, res)[0])
        self.assertFalse(sm.check_no_leak(row, res)[0])
        out = sm.evaluate(row, res)
        self.assertFalse(out["passed"])
        self.assertAlmostEqual(out["min_gap_dp"], -0.6)
        # Resting on the floor (reading dp/2) and touching (reading dp): 0 gaps.
        touch = {"min_body_wall_gap": {"value": 0.5 * dp, "t": 0.2},
                 "min_body_body_gap": {"value": 1.0 * dp, "t": 0.3},
                 "fluid_inside_bodies": {"end": 0, "max": 0}}
        res = result(summary(diag=touch))
        self.assertTrue(sm.check_overlap(row, res)[0])
        self.assertAlmostEqual(sm.evaluate(row, res)["min_gap_dp"], 0.0)
        through = dict(touch, min_body_wall_gap={"value": -0.05 * dp, "t": 0.2})
        self.assertFalse(sm.check_floor(row, result(summary(diag=through)))[0])
        # A lattice shell's outer nodes count as on the surface: the reading
        # is the gap (-0.4 dp passes, -0.6 fails).
        lattice = {"bodies": [{"shell": {"placement": "lattice"}}] * 2}
        diag = dict(touch, min_body_wall_gap={"value": -0.4 * dp, "t": 0.2})
        self.assertTrue(sm.check_floor(row, result(summary(diag=diag, scene=lattice)))[0])
        diag = dict(touch, min_body_wall_gap={"value": -0.6 * dp, "t": 0.2})
        self.assertFalse(sm.check_floor(row, result(summary(diag=diag, scene=lattice)))[0])
        self.assertEqual((out["inside_end"], out["inside_max"]), (0, 2))

    def test_removed_must_match_the_mass(self):
        row = row_of("escape_jet_modern")
        good = summary(diag={"fluid_mass": {"relative_change": -40 / 100}}, removed=40, fluid=60)
        self.assertTrue(sm.check_removed(row, result(good))[0])
        bad = summary(diag={"fluid_mass": {"relative_change": -0.3}}, removed=40, fluid=60)
        self.assertFalse(sm.check_removed(row, result(bad))[0])

    def test_bounded_energy(self):
        row = row_of("slosh_resonance_modern")
        t = [i * 0.1 for i in range(201)]
        saturated = [1.0 - math.exp(-ti) for ti in t]
        self.assertTrue(sm.check_bounded(row, result(summary(), probes={"t": t,
                                                                         "ke": saturated}))[0])
        growing = [ti * ti for ti in t]  # (20/15)^2 = 1.78 > 1.25
        self.assertFalse(sm.check_bounded(row, result(summary(), probes={"t": t,
                                                                          "ke": growing}))[0])


class Verdicts(unittest.TestCase):
    def test_failed_run_reports_its_message(self):
        row = row_of("exit_v2_paper")
        msg = ("unstable at t = 0.0812 s (step 900, dt = 1e-05 s): fluid particle 12 has a "
               "density out of the range [0.5, 2] rho0 at position [0.3 0 0.28] (x y z)")
        diag = {"max_density_deviation": {"value": 0.52}}
        out = sm.evaluate(row, result(summary("error", msg, diag), rc=1))
        self.assertFalse(out["survived"])
        self.assertFalse(out["passed"])
        self.assertEqual(out["t_fail"], 0.0812)
        self.assertEqual(out["where"], "0.3 0 0.28")
        self.assertEqual(out["max_drho"], 0.52)

    def test_time_out_and_expected_fault(self):
        row = row_of("exit_v2_modern")
        out = sm.evaluate(row, result({}, rc=None))
        self.assertFalse(out["passed"])
        self.assertIn("wall-time limit", out["why"])
        runaway = row_of("escape_runaway_modern")
        msg = ("unstable at t = 0 s (step 0): fluid particle 100 runs away at |v| = 1e+12 m/s "
               "...; caught before the neighbour search")
        self.assertTrue(sm.evaluate(runaway, result(summary("error", msg), rc=1))["passed"])
        self.assertFalse(sm.evaluate(runaway, result(summary(), rc=0))["passed"])


class Matrix(unittest.TestCase):
    def test_rows_cover_the_issue(self):
        rows = stress_scenes.all_rows()
        names = [r.name for r in rows]
        self.assertEqual(len(names), len(set(names)))
        light = [r for r in rows if r.item == 2]
        # 4 density ratios x 4 intervals x 2 force transfers x 2 presets.
        self.assertEqual(len(light), 64)
        self.assertEqual(len([r for r in rows if r.item == 5]), 30)
        self.assertTrue(all(r.preset == "modern" for r in rows if r.quick))
        for r in rows:
            self.assertTrue(all(c in sm.CHECKS for c in r.checks), r.name)

    def test_yaml_values(self):
        self.assertEqual(stress.yaml_value({"a": [1, 0.5, True], "b": "auto"}),
                         "{a: [1, 0.5, true], b: auto}")
        self.assertEqual(stress.yaml_value("x: y"), '"x: y"')


if __name__ == "__main__":
    unittest.main()
