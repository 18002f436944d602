"""The response analysis of tools/response_sph.py on a synthetic run: the
resolved scene of configs/wave_response_box_2d.yaml (from a one-step floatsph
run; needs the binary in $FLOATSPH_BINARY) with bodies.csv and probes.csv
replaced by records of known heave, roll, sway, drift and incident and
reflected waves; the motions per incident amplitude, the drift and the
linear-theory values it compares with must come back."""
import csv
import math
import os
import sys
import tempfile
import unittest

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "tools"))
import response_sph  # noqa: E402
from floatsph_validation import radiation_bem as rb  # noqa: E402
from floatsph_validation import runner  # noqa: E402

COLUMNS = ["t", "body", "x", "y", "z", "qw", "qx", "qy", "qz", "vx", "vy", "vz", "wx", "wy", "wz", "fx",
           "fy", "fz", "mx", "my", "mz"]


class ResponseAnalysis(unittest.TestCase):
    def test_known_motions_come_back(self):
        binary = runner.find_binary()
        scene = os.path.join(runner.SOURCE_DIR, "configs", "wave_response_box_2d.yaml")
        with tempfile.TemporaryDirectory() as tmp:
            out = os.path.join(tmp, "run")
            rc, _ = runner.run_case(binary, scene, out, ["time.max_steps=1"])
            self.assertEqual(rc, 0)
            summary = runner.read_summary(out)
            w = summary["waves"]
            period, k = w["period"], w["wavenumber"]
            om = 2 * math.pi / period
            t = np.arange(0.0, 11 * period + 1e-9, period / 50)
            x0, z0 = 2.614, 0.215
            heave, roll, sway, drift = 0.013, 0.05, 0.004, 0.002
            # Roll about y: q = (cos(theta/2), 0, sin(theta/2), 0).
            theta = roll * np.cos(om * t + 0.4)
            rows = [[ti, "box", x0 + drift + sway * np.sin(om * ti), 0, z0 + heave * np.cos(om * ti - 1.0),
                     math.cos(th / 2), 0, math.sin(th / 2), 0] + [0] * 12 for ti, th in zip(t, theta)]
            with open(os.path.join(out, "bodies.csv"), "w", newline="") as f:
                wr = csv.writer(f)
                wr.writerow(COLUMNS)
                wr.writerows(rows)
            a_i, a_r = 0.0095, 0.002
            xa, xb = 0.955, 1.370
            eta = lambda x: 0.25 + a_i * np.cos(om * t - k * x) + a_r * np.cos(om * t + k * x + 0.7)  # noqa: E731
            with open(os.path.join(out, "probes.csv"), "w", newline="") as f:
                wr = csv.writer(f)
                wr.writerow(["t", "eta_a", "eta_b"])
                wr.writerows(zip(t, eta(xa), eta(xb)))
            r = response_sph.analyse(out, periods=5)
        self.assertAlmostEqual(r["incident_amplitude"], a_i, delta=1e-9)
        self.assertAlmostEqual(r["reflected_amplitude"], a_r, delta=1e-9)
        self.assertAlmostEqual(r["heave_rao"], heave / a_i, delta=1e-6)
        self.assertAlmostEqual(r["roll_rao"], roll / a_i, delta=1e-6)
        self.assertAlmostEqual(r["sway_rao"], sway / a_i, delta=1e-6)
        self.assertAlmostEqual(r["mean_sway_offset"], drift, delta=1e-9)
        self.assertAlmostEqual(r["mean_spring_force"], 20 * drift, delta=1e-8)
        self.assertAlmostEqual(r["window"][1] - r["window"][0], 5 * period, delta=1e-9)
        # The section (draft 0.1), G 0.035 m below the waterline, and the spring at G.
        self.assertAlmostEqual(r["draft"], 0.1, delta=1e-12)
        self.assertAlmostEqual(r["zg"], -0.035, delta=1e-12)
        s = rb.Solution(rb.rectangle(0.2, 0.1), om, 0.25)
        xi = rb.response(s, 20.0, 0.109, (0.0, -0.035), 20.0, -0.035)
        self.assertAlmostEqual(r["heave_rao_bem"], abs(xi[1]), delta=1e-9)
        self.assertAlmostEqual(r["roll_rao_bem"], abs(xi[2]), delta=1e-9)
        self.assertAlmostEqual(r["drift_force_bem"], s.drift_force(xi, a_i), delta=1e-12)


if __name__ == "__main__":
    unittest.main()
