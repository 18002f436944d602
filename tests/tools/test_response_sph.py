"""The response analysis of tools/response_sph.py on a synthetic run: the
resolved scene of configs/wave_response_box_2d.yaml (from a one-step floatsph
run; needs the binary in $FLOATSPH_BINARY) with bodies.csv and probes.csv
replaced by records of known heave, roll, sway, drift and incident and
reflected waves; the motions per incident amplitude, the drift and the
linear-theory values it compares with must come back; with an empty flume's
record beside it, the motions per the wave at the body's x; and a long
record's motions and mooring tensions window by window."""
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


def one_step_run(out):
    """The resolved scene of wave_response_box_2d.yaml in out (summary.json)."""
    scene = os.path.join(runner.SOURCE_DIR, "configs", "wave_response_box_2d.yaml")
    rc, _ = runner.run_case(runner.find_binary(), scene, out, ["time.max_steps=1"])
    return rc


def write_csv(path, header, rows):
    with open(path, "w", newline="") as f:
        wr = csv.writer(f)
        wr.writerow(header)
        wr.writerows(rows)


class ResponseAnalysis(unittest.TestCase):
    def test_known_motions_come_back(self):
        with tempfile.TemporaryDirectory() as tmp:
            out = os.path.join(tmp, "run")
            self.assertEqual(one_step_run(out), 0)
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
            # The empty flume: incident 0.0098 at the pair, 0.0093 at the body's x.
            empty = os.path.join(tmp, "empty")
            os.mkdir(empty)
            a_e, a_b = 0.0098, 0.0093
            write_csv(os.path.join(empty, "probes.csv"), ["t", "eta_a", "eta_b", "eta_at_body"],
                      zip(t, 0.25 + a_e * np.cos(om * t - k * xa), 0.25 + a_e * np.cos(om * t - k * xb),
                          0.25 + a_b * np.cos(om * t - k * x0 + 0.3)))
            re = response_sph.analyse(out, periods=5, empty_dir=empty)
        self.assertAlmostEqual(re["empty_incident_amplitude"], a_e, delta=1e-9)
        self.assertAlmostEqual(re["amplitude_at_body"], a_b, delta=1e-9)
        self.assertAlmostEqual(re["body_over_incident"], a_b / a_e, delta=1e-9)
        self.assertAlmostEqual(re["heave_rao_body"], heave / a_b, delta=1e-6)
        self.assertAlmostEqual(re["roll_rao_body"], roll / a_b, delta=1e-6)
        self.assertAlmostEqual(re["sway_rao_body"], sway / a_b, delta=1e-6)
        self.assertAlmostEqual(re["heave_error_body"], heave / a_b / re["heave_rao_bem"] - 1, delta=1e-6)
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

    def test_windows_of_a_long_record(self):
        # 30 periods: heave 10 mm, then 11 mm from the third window on; a line whose tension
        # is 2 + 0.3 cos(w t) N throughout.
        with tempfile.TemporaryDirectory() as tmp:
            out = os.path.join(tmp, "run")
            self.assertEqual(one_step_run(out), 0)
            w = runner.read_summary(out)["waves"]
            period = w["period"]
            om = 2 * math.pi / period
            arrival = w["ramp"] + (2.614 - w["paddle_face_x"]) / w["group_speed"]
            start = math.ceil(arrival / period) * period
            t = np.arange(0.0, 30 * period + 1e-9, period / 50)
            change = start + 10 * period
            heave = np.where(t > change + 1e-3 * period, 0.011, 0.010)
            rows = [[ti, "box", 2.614 + 0.004 * np.cos(om * ti), 0, 0.215 + hv * np.sin(om * ti), 1, 0, 0, 0]
                    + [0] * 12 for ti, hv in zip(t, heave)]
            write_csv(os.path.join(out, "bodies.csv"), COLUMNS, rows)
            write_csv(os.path.join(out, "moorings.csv"), ["t", "line", "body", "tension", "stretch", "fx", "fy", "fz"],
                      [[ti, "chain", "box", 2 + 0.3 * np.cos(om * ti), 0, 0, 0, 0] for ti in t])
            r = response_sph.windows(out, every=5)
        first = r["windows"][0]["window"][0]
        self.assertAlmostEqual(first, start, delta=1e-9)
        self.assertGreaterEqual(first, arrival)
        self.assertEqual(len(r["windows"]), int((30 * period - start) / (5 * period) + 1e-9))
        for win in r["windows"]:
            expected = 0.011 if win["window"][0] >= change - 1e-9 else 0.010
            self.assertAlmostEqual(win["heave"], expected, delta=1e-9)
            self.assertAlmostEqual(win["sway"], 0.004, delta=1e-9)
            self.assertAlmostEqual(win["roll_deg"], 0.0, delta=1e-9)
            self.assertAlmostEqual(win["lines"]["chain"]["mean"], 2.0, delta=1e-9)
            self.assertAlmostEqual(win["lines"]["chain"]["amplitude"], 0.3, delta=1e-9)
            self.assertAlmostEqual(win["lines"]["chain"]["largest"], 2.3, delta=1e-9)
        self.assertAlmostEqual(r["largest_change_from_first"]["heave"], 0.1, delta=1e-9)
        self.assertAlmostEqual(r["largest_change_from_first"]["chain_mean"], 0.0, delta=1e-9)


class InWavesCoarse(unittest.TestCase):
    """configs/wave_response_box_2d.yaml at dp 0.025 (8 particles per beam, 4
    per draft) in waves of T = 1.5 s (kh 0.72, away from the heave resonance
    near 0.85 s and the roll resonance near 1.2 s), 11 periods, the last 5
    fitted, and the same flume without the body for the wave at its x.
    Linear theory there: heave/A 1.136, sway/A 1.488. Measured: heave -6.4 %,
    sway -0.8 %, the wave at the body 0.985 of the pair's incident wave
    (about 120 CPU seconds; README, Radiation and response in waves:
    measurements, the sweep over 14 periods). The bounds: heave and sway per the wave at the body within 10 % of linear
    theory (the issue's target away from resonance), the wave at the body
    within 10 % of the incident wave at the probe pair."""

    def test_heave_and_sway_against_linear_theory(self):
        binary = runner.find_binary()
        scene = os.path.join(runner.SOURCE_DIR, "configs", "wave_response_box_2d.yaml")
        with tempfile.TemporaryDirectory() as tmp:
            resolved = response_sph.read_scene(binary, scene, [], tmp)
            sets, info = response_sph.period_sets(resolved, 1.5)
            out, empty = os.path.join(tmp, "run"), os.path.join(tmp, "empty")
            for folder, s in ((out, sets), (empty, info["empty_sets"])):
                rc, _ = runner.run_case(binary, scene, folder, s)
                if rc != 0:
                    with open(os.path.join(folder, "run.log")) as f:
                        self.fail("floatsph exited %d: %s" % (rc, f.read()[-2000:]))
            r = response_sph.analyse(out, 5, empty)
        response_sph.print_result(r)
        self.assertAlmostEqual(r["window"][1] - r["window"][0], 5 * 1.5, delta=1e-6)
        self.assertGreater(r["window"][0], r["waves_arrive"])
        self.assertLess(abs(r["body_over_incident"] - 1), 0.10)
        self.assertLess(abs(r["heave_error_body"]), 0.10)
        self.assertLess(abs(r["sway_error_body"]), 0.10)


if __name__ == "__main__":
    unittest.main()
