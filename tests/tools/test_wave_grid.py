"""Checks of tools/wave_grid.py without the solver: each grid point's flume
(dispersion, whole layers of dp, probes at whole wavelengths, the damping
zone past them, a window after the wave's front) and the analysis of a run
folder made up with a known height at each probe."""
import csv
import json
import math
import os
import sys
import tempfile
import unittest

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "tools"))
from floatsph_validation import wave_analysis as wa  # noqa: E402
import wave_grid  # noqa: E402


class Flume(unittest.TestCase):
    def test_the_wave_and_the_spacing(self):
        for kh, s in ((0.5, 0.01), (1.2, 0.03), (3.0, 0.05)):
            scene, info = wave_grid.flume(kh, s, depth=0.25, per_depth=10, per_length=50,
                                          lengths=3)
            T, L = info["period"], info["wavelength"]
            # The period solves the dispersion relation for k = kh / h.
            self.assertAlmostEqual(wa.wavenumber(T, 0.25) * 0.25, kh, delta=1e-9)
            self.assertAlmostEqual(info["height"], s * L, delta=1e-12)
            self.assertAlmostEqual(scene["waves"]["height"], s * L, delta=1e-7)
            # dp: whole layers of the depth, at least 10 per depth and 50 per L.
            layers = 0.25 / info["dp"]
            self.assertAlmostEqual(layers, round(layers), delta=1e-9)
            self.assertGreaterEqual(layers, 10 - 1e-9)
            self.assertGreaterEqual(L / info["dp"], 50 - 1e-9)
            self.assertEqual(scene["fluid"]["dp"], info["dp"])
            # Probes at 0.5, 1, 2, 3 L from the face and the pair's partner.
            xs = {p["name"]: p["x"] for p in scene["probes"]}
            for n in (1, 2, 3):
                self.assertAlmostEqual((xs["eta_%dL" % n] - wave_grid.FACE) / L, n, delta=1e-5)
            self.assertAlmostEqual((xs["eta_2L_b"] - xs["eta_2L"]) / L, 0.23, delta=1e-5)
            # The zone starts half a wavelength past the last probe.
            zone = scene["damping_zones"][0]
            self.assertAlmostEqual(zone["start"] - xs["eta_3L"], 0.5 * L, delta=1e-5)
            self.assertLess(zone["end"], scene["domain"]["tank"]["max"][0])
            # The paddle's face at FACE, at least 4 dp thick.
            body = scene["bodies"][0]
            face = body["position"][0] + 0.5 * body["shape"]["size"][0]
            self.assertAlmostEqual(face, wave_grid.FACE, delta=1e-12)
            self.assertGreaterEqual(body["shape"]["size"][0], 4 * info["dp"] - 1e-12)
            # The window opens after the front (group velocity) passed 3 L.
            cg = wave_grid.group_velocity(T, L, 0.25)
            self.assertGreater(info["window"][0], scene["waves"]["ramp"] + 3 * L / cg)
            self.assertAlmostEqual(info["window"][1] - info["window"][0], 5 * T, delta=1e-9)
            self.assertGreaterEqual(scene["time"]["end"], info["window"][1])


class Analysis(unittest.TestCase):
    def test_heights_pair_and_decay_of_a_made_up_run(self):
        scene, info = wave_grid.flume(1.2, 0.03, lengths=3)
        T, L, H = info["period"], info["wavelength"], info["height"]
        w, k = 2 * math.pi / T, 2 * math.pi / L
        decay = 0.04  # 4 % lower per wavelength
        a_r = 0.02  # a reflected wave of 2 % of the incident at the pair
        with tempfile.TemporaryDirectory() as d:
            t = np.arange(0.0, scene["time"]["end"], T / 50)
            cols = {"t": t}
            for p in scene["probes"]:
                n = (p["x"] - wave_grid.FACE) / L
                amp = 0.5 * H * (1 - decay) ** n
                cols[p["name"]] = (0.25 + amp * np.cos(w * t - k * p["x"]) +
                                   a_r * 0.5 * H * np.cos(w * t + k * p["x"]))
            with open(os.path.join(d, "probes.csv"), "w", newline="") as f:
                wr = csv.writer(f)
                wr.writerow(list(cols))
                for i in range(len(t)):
                    wr.writerow([cols[c][i] for c in cols])
            summary = {"status": "ok", "particles": {"fluid": 2670}, "sim_time": float(t[-1]),
                       "wall_seconds": 100.0, "threads": 1, "scene": scene,
                       "waves": {"period": T, "depth": 0.25, "height": H, "wavenumber": k,
                                 "wavelength": L, "paddle_face_x": wave_grid.FACE}}
            with open(os.path.join(d, "summary.json"), "w") as f:
                json.dump(summary, f)
            row = wave_grid.analyse_one(d, info)
        self.assertEqual(row["status"], "ok")
        # The reflected part beats with the incident: heights within a_r of it.
        for n in (1, 2, 3):
            self.assertAlmostEqual(row["H_%dL" % n], (1 - decay) ** n, delta=a_r + 1e-3)
        self.assertAlmostEqual(row["incident_2L"], (1 - decay) ** 2, delta=0.01)
        self.assertAlmostEqual(row["crest_trough_2L"], (1 - decay) ** 2, delta=a_r + 2e-3)
        self.assertAlmostEqual(row["kr_2L"], a_r / (1 - decay) ** 2, delta=0.01)
        self.assertAlmostEqual(row["decay_per_L"], -decay, delta=0.012)
        self.assertAlmostEqual(row["cpu_s_per_period"], 100.0 * T / t[-1], delta=1e-9)
        self.assertEqual(row["particles"], 2670)

    def test_crest_to_trough_of_a_steep_record(self):
        # 0.015 cos wt + 0.005 cos 2wt: crest 0.02 at wt = 0, trough -0.010625
        # at cos wt = -3/4: height 0.030625, where the first harmonic alone
        # gives 0.03.
        T = 1.3
        t = np.arange(0.0, 10.0, T / 400)
        w = 2 * math.pi / T
        eta = 0.015 * np.cos(w * t) + 0.005 * np.cos(2 * w * t) + 0.005
        self.assertAlmostEqual(wave_grid.crest_to_trough(t, eta, T, 2.0, 2.0 + 5 * T), 0.030625,
                               delta=2e-6)

    def test_a_failed_run_is_a_row_with_its_message(self):
        _, info = wave_grid.flume(3.0, 0.05, lengths=3)
        with tempfile.TemporaryDirectory() as d:
            with open(os.path.join(d, "summary.json"), "w") as f:
                json.dump({"status": "unstable", "message": "unstable at t = 1 s"}, f)
            row = wave_grid.analyse_one(d, info)
        self.assertEqual(row["status"], "unstable at t = 1 s")
        self.assertNotIn("H_1L", row)


if __name__ == "__main__":
    unittest.main()
