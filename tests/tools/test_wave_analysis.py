"""Checks of the wave-flume analysis (tools/floatsph_validation/wave_analysis.py)
on synthetic records: the dispersion relation, the first harmonic, the
two-probe separation (Goda & Suzuki 1976), a paddle's own reflection, and a
long record's height window by window (tools/wave_analysis.py --every)."""
import cmath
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
import wave_analysis as wave_tool  # noqa: E402


class WaveAnalysis(unittest.TestCase):
    def test_wavenumber_against_bisection(self):
        # T = 2 s, h = 1 m: k = 1.204743244601 (bisection, 200 halvings).
        self.assertAlmostEqual(wa.wavenumber(2.0, 1.0), 1.204743244601, delta=1e-11)
        self.assertAlmostEqual(wa.wavenumber(1.0, 0.25), 4.818972978402874, delta=1e-11)

    def test_first_harmonic(self):
        w = 2 * math.pi / 1.3
        t = np.arange(0, 10, 0.005)
        eta = 0.1 + 0.02 * np.cos(w * t - 0.7) + 0.003 * np.cos(2 * w * t)
        mean, c = wa.first_harmonic(t, eta, w, 1.0, 1.0 + 5 * 1.3)
        self.assertAlmostEqual(abs(c), 0.02, delta=1e-5)
        self.assertAlmostEqual(cmath.phase(c), 0.7, delta=1e-3)
        self.assertAlmostEqual(mean, 0.1, delta=1e-5)

    def record(self, x, a_i, a_r, p_i, p_r, w, k):
        t = np.arange(0, 12, 0.004)
        return t, a_i * np.cos(w * t - k * x + p_i) + a_r * np.cos(w * t + k * x + p_r)

    def test_separation_and_paddle_reflection(self):
        w, k = 2 * math.pi / 1.2, 3.3756
        for dx in (0.3, 0.6):
            t, e1 = self.record(2.0, 0.02, 0.003, 0.4, -1.9, w, k)
            _, e2 = self.record(2.0 + dx, 0.02, 0.003, 0.4, -1.9, w, k)
            _, c1 = wa.first_harmonic(t, e1, w, 0, 12)
            _, c2 = wa.first_harmonic(t, e2, w, 0, 12)
            inc, ref = wa.separate(c1, c2, k, dx)
            self.assertAlmostEqual(inc, 0.02, delta=1e-9)
            self.assertAlmostEqual(ref, 0.003, delta=1e-9)
        # Early: incident alone; late: the paddle sent back 0.1 of a_R.
        early = (0.02 + 0j, 0j)
        late = (0.02 + 0.1 * 0.015 * cmath.exp(1j * 0.8), 0.015 + 0j)
        self.assertAlmostEqual(wa.paddle_reflection(early, late), 0.1, delta=1e-12)
        with self.assertRaises(ValueError):
            wa.separate(0.01 + 0j, 0.01 + 0j, math.pi, 1.0)

    def test_decay_per_wavelength(self):
        x = [1.0, 2.0, 3.0]
        h = [0.03 * math.exp(-0.05 * (xi - 1.0)) for xi in x]
        self.assertAlmostEqual(wa.decay_per_wavelength(x, h, 2.0), math.exp(-0.1) - 1, delta=1e-12)

    def test_height_window_by_window(self):
        # A 1.0 s wave whose height falls by 3 % after 20 s at the second
        # probe and not at the first: windows of 5 periods over 5-35 s.
        period, depth = 1.0, 0.25
        k = wa.wavenumber(period, depth)
        w = 2 * math.pi / period
        t = np.arange(0, 40, 0.02)
        a1 = 0.01 * np.ones_like(t)
        a2 = np.where(t > 20, 0.0097, 0.01)
        with tempfile.TemporaryDirectory() as out:
            summary = {"waves": {"period": period, "depth": depth, "height": 0.02, "wavenumber": k,
                                 "wavelength": 2 * math.pi / k, "paddle_face_x": 0.125},
                       "scene": {"probes": [{"name": "a", "type": "elevation", "x": 1.0},
                                            {"name": "b", "type": "elevation", "x": 2.0}]}}
            with open(os.path.join(out, "summary.json"), "w") as f:
                json.dump(summary, f)
            with open(os.path.join(out, "probes.csv"), "w", newline="") as f:
                wr = csv.writer(f)
                wr.writerow(["t", "a", "b"])
                wr.writerows(zip(t, 0.25 + a1 * np.cos(w * t - k), 0.25 + a2 * np.cos(w * t - 2 * k)))
            # Windows from 5.01 s: none holds samples on both sides of 20 s.
            r = wave_tool.over_windows(out, 5.01, 35.01, 5)
        self.assertEqual(len(r["windows"]), 6)
        for i, win in enumerate(r["windows"]):
            self.assertAlmostEqual(win["window"][0], 5.01 + 5 * i, delta=1e-9)
            self.assertAlmostEqual(win["probes"][0]["first_harmonic_height"], 0.02, delta=1e-9)
            self.assertAlmostEqual(win["probes"][1]["first_harmonic_height"],
                                   0.02 if i < 3 else 0.0194, delta=1e-9)
        self.assertAlmostEqual(r["change"]["a"]["largest_change_from_first"], 0.0, delta=1e-9)
        self.assertAlmostEqual(r["change"]["b"]["largest_change_from_first"], 0.03, delta=1e-9)


if __name__ == "__main__":
    unittest.main()
