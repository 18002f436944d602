"""Heave added mass and damping from a forced-heave run (tools/radiation_sph.py):
the fit on synthetic records (Fit), and SPH runs of
configs/radiation_box_2d.yaml (ForcedHeaveCoarse, dp 0.025) and
configs/radiation_circle_2d.yaml (ForcedHeaveCircle) against the
boundary-element solution (they need the floatsph binary in $FLOATSPH_BINARY)."""
import math
import os
import sys
import tempfile
import unittest

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "tools"))
import radiation_sph  # noqa: E402
from floatsph_validation import radiation_fit as rf  # noqa: E402
from floatsph_validation import runner  # noqa: E402


def forced_record(a33, b33, c33, f0, za, period, ramp, noise=0.0, seed=1):
    """z = r(t) za sin(wt) and the linear force on it, F = f0 - c33 z - a33 z'' - b33 z',
    plus a second harmonic and optional white noise."""
    w = 2 * math.pi / period
    t = np.arange(0.0, 8 * period, period / 50)
    tt = np.minimum(t, ramp)
    r = 0.5 * (1 - np.cos(math.pi * tt / ramp))
    dr = np.where(t < ramp, 0.5 * math.pi / ramp * np.sin(math.pi * tt / ramp), 0.0)
    ddr = np.where(t < ramp, 0.5 * (math.pi / ramp) ** 2 * np.cos(math.pi * tt / ramp), 0.0)
    s, c = np.sin(w * t), np.cos(w * t)
    z = za * r * s
    v = za * (dr * s + r * w * c)
    acc = za * ((ddr - r * w * w) * s + 2 * dr * w * c)
    f = f0 - c33 * z - a33 * acc - b33 * v + 0.1 * c33 * za * np.cos(2 * w * t + 0.3)
    if noise:
        f = f + np.random.default_rng(seed).normal(0.0, noise, t.size)
    return t, z, f


class Fit(unittest.TestCase):
    def test_whole_periods_end_at_the_last_sample(self):
        t = np.arange(0, 5.0001, 0.01)
        t0, t1 = rf.whole_periods(t, 0.6, 1.9)
        self.assertAlmostEqual(t1, 5.0)
        self.assertAlmostEqual(t0, 5.0 - 5 * 0.6)
        with self.assertRaises(ValueError):
            rf.whole_periods(t, 0.6, 4.5)

    def test_exact_coefficients_from_a_linear_record(self):
        period, ramp = 0.6344, 1.2688
        t, z, f = forced_record(17.9, 36.6, 1962.0, 196.2, 0.01, period, ramp)
        t0, t1 = rf.whole_periods(t, period, ramp + period)
        r = rf.heave_coefficients(t, z, f, 2 * math.pi / period, 1962.0, t0, t1)
        self.assertAlmostEqual(r["a33"], 17.9, delta=1e-6)
        self.assertAlmostEqual(r["b33"], 36.6, delta=1e-5)
        self.assertAlmostEqual(r["mean_force"], 196.2, delta=1e-6)
        self.assertAlmostEqual(r["heave_amplitude"], 0.01, delta=1e-12)

    def test_section_takes_the_level_the_fluid_stands_at(self):
        # 0.25 m of water is 13 layers of dp 0.02 (0.26 m) and 10 of 0.025.
        scene = {"fluid": {"dp": 0.02, "blocks": [{"box": {"min": [-1.0, 0.0], "max": [1.0, 0.25]}}]},
                 "domain": {"tank": {"min": [-1.0, 0.0]}},
                 "bodies": [{"name": "box", "motion": "prescribed", "prescribed": {"type": "sinusoid"},
                             "shape": {"type": "box", "size": [0.2, 0.2]}, "position": [0.0, 0.25]}]}
        sec = radiation_sph.section(scene)
        self.assertAlmostEqual(sec["level"], 0.26, delta=1e-12)
        self.assertAlmostEqual(sec["depth"], 0.26, delta=1e-12)
        self.assertAlmostEqual(sec["draft"], 0.11, delta=1e-12)
        self.assertAlmostEqual(sec["area"], 0.022, delta=1e-12)
        scene["fluid"]["dp"] = 0.025
        sec = radiation_sph.section(scene)
        self.assertAlmostEqual(sec["level"], 0.25, delta=1e-12)
        self.assertAlmostEqual(sec["draft"], 0.10, delta=1e-12)

    def test_noise_averages_out(self):
        # Noise of 10 % of the force amplitude on 250 samples: 1 % at most in a33.
        period = 0.5
        w = 2 * math.pi / period
        t, z, f = forced_record(20.0, 10.0, 1962.0, 196.2, 0.01, period, 2 * period, noise=3.0)
        t0, t1 = rf.whole_periods(t, period, 3 * period)
        r = rf.heave_coefficients(t, z, f, w, 1962.0, t0, t1)
        self.assertLess(abs(r["a33"] / 20.0 - 1), 0.01)
        self.assertLess(abs(r["b33"] - 10.0) * w, 0.01 * 20.0 * w * w)
        self.assertGreater(r["residual_rms"], 2.5)  # the noise and the second harmonic are left


def run_forced_heave(test, scene_name, dp):
    """Runs configs/SCENE_NAME at dp in a temporary folder; its analysis."""
    scene = os.path.join(runner.SOURCE_DIR, "configs", scene_name)
    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, "run")
        rc, _ = runner.run_case(runner.find_binary(), scene, out, ["fluid.dp=%g" % dp])
        test.assertEqual(rc, 0, open(os.path.join(out, "run.log")).read()[-2000:])
        r = radiation_sph.analyse(out)
    radiation_sph.print_result(r)
    return r


class ForcedHeaveCoarse(unittest.TestCase):
    """configs/radiation_box_2d.yaml at dp 0.025 (8 particles per beam, 4 per
    draft, 10 per depth: the depth a whole number of dp): omega sqrt(B/2g) =
    1, BEM a33 = 20.06 kg/m, b33 = 28.45 kg/m/s (B/T = 2, h/T = 2.5).
    Measured at this dp (README, Radiation and response in waves:
    measurements): a33 +5.7 %, b33 +115 % (2.15 times the BEM: the flow
    separating at the box's two sharp bottom corners dissipates what the
    waves do not carry away; the circle below has no corners), mean force
    -0.1 % of rho g B T. The bounds: a33 within 10 % (the issue's target),
    b33 above the BEM's (dissipation only adds) and below 3 times it, the
    mean within 3 %."""

    def test_added_mass_and_damping_against_bem(self):
        r = run_forced_heave(self, "radiation_box_2d.yaml", 0.025)
        self.assertAlmostEqual(r["heave_amplitude"], 0.01, delta=1e-4)
        self.assertEqual(r["periods_fitted"], 5)
        self.assertLess(abs(r["mean_force_error"]), 0.03)
        self.assertLess(abs(r["a33_error"]), 0.10)
        self.assertGreater(r["b33"], r["b33_bem"])
        self.assertLess(r["b33"], 3.0 * r["b33_bem"])


class ForcedHeaveCircle(unittest.TestCase):
    """configs/radiation_circle_2d.yaml at dp 0.0125 (8 particles per radius):
    the half-immersed circle of the box's beam and draft, omega sqrt(B/2g) = 1,
    BEM a33 = 9.48 kg/m, b33 = 69.26 kg/m/s. With no corner to separate at,
    the damping is the radiation's: measured a33 -3.3 %, b33 +3.2 %, mean
    force +1.1 % of rho g pi R^2 / 2 (at dp 0.01 over six frequencies, README:
    b33 +2 to +12 %). The bounds: a33 and b33 within 10 % of the BEM (the
    issue's target), the mean within 3 %; the box's b33 is twice the BEM."""

    def test_added_mass_and_damping_against_bem(self):
        r = run_forced_heave(self, "radiation_circle_2d.yaml", 0.0125)
        self.assertEqual(r["shape"], "circle")
        self.assertAlmostEqual(r["heave_amplitude"], 0.01, delta=1e-4)
        self.assertEqual(r["periods_fitted"], 5)
        self.assertLess(abs(r["mean_force_error"]), 0.03)
        self.assertLess(abs(r["a33_error"]), 0.10)
        self.assertLess(abs(r["b33_error"]), 0.10)


if __name__ == "__main__":
    unittest.main()
