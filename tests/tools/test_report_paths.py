"""Validation reports print no absolute path (tools/validate.py,
tools/floatsph_validation/shown_paths.py): a report built from a tiny fake
run folder outside the repository, and one with the binary inside it."""
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
import unittest

TOOLS = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools")
sys.path.insert(0, TOOLS)
from floatsph_validation import runner  # noqa: E402
from floatsph_validation.shown_paths import shown_path, without_absolute_paths  # noqa: E402
import validate  # noqa: E402

# An absolute path: a slash that starts a word (not the one in m/s or 1/2).
ABSOLUTE = re.compile(r"(?:^|[\s`'\"(\[=:,])/[A-Za-z0-9_.]")

CASE = "cylinder_buoyant_rise"


def absolute_paths_in(text):
    return [text[max(0, m.start() - 30):m.end() + 30] for m in ABSOLUTE.finditer(text)]


class ReportFromFakeRun(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.mkdtemp(prefix="floatsph_report_paths_")
        self.addCleanup(shutil.rmtree, self.tmp)
        # A stand-in binary (validate only checks that it is a big executable file).
        self.binary = os.path.join(self.tmp, "bin", "floatsph")
        os.makedirs(os.path.dirname(self.binary))
        with open(self.binary, "w") as f:
            f.write("#!/bin/sh\nexit 3\n" + "#" * 120000 + "\n")
        os.chmod(self.binary, 0o755)
        # One finished run whose message names a file by its absolute path.
        self.run_dir = os.path.join(self.tmp, "out", "coarse", "modern", CASE)
        os.makedirs(self.run_dir)
        summary = dict(status="error", message="could not write %s" % os.path.join(self.run_dir, "probes.csv"),
                       dimension=2, particles=dict(fluid=10, wall=5, body=2), steps=3, sim_time=0.01,
                       wall_seconds=0.5, scene=dict(name=CASE))
        with open(os.path.join(self.run_dir, "summary.json"), "w") as f:
            json.dump(summary, f)

    def test_report_and_metrics_name_no_absolute_path(self):
        r = subprocess.run([sys.executable, os.path.join(TOOLS, "validate.py"), "--no-run", "--out", "out",
                            "--binary", self.binary, "--variants", "modern", CASE],
                           cwd=self.tmp, capture_output=True, text=True)
        self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
        with open(os.path.join(self.tmp, "out", "coarse", "REPORT.md")) as f:
            report = f.read()
        with open(os.path.join(self.run_dir, "metrics.json")) as f:
            metrics = f.read()
        for name, text in (("REPORT.md", report), ("metrics.json", metrics)):
            self.assertNotIn(self.tmp, text, name)
            self.assertNotIn(runner.SOURCE_DIR, text, name)
            self.assertEqual(absolute_paths_in(text), [], name)
        # The binary outside the repository and the report's folder: its name.
        self.assertIn("Binary: `floatsph`;", report)
        # The run's file, relative to the report's folder (out/coarse).
        self.assertIn("could not write modern/%s/probes.csv" % CASE, report)
        self.assertEqual(json.loads(metrics)["out_dir"], ".")
        self.assertEqual(json.loads(metrics)["message"], "could not write probes.csv")

    def test_binary_inside_the_repository_is_relative_to_its_root(self):
        path = os.path.join(self.tmp, "REPORT.md")
        validate.write_report(path, "coarse", {"modern": []},
                              os.path.join(runner.SOURCE_DIR, "build", "floatsph"), 1)
        with open(path) as f:
            report = f.read()
        self.assertIn("Binary: `build/floatsph`;", report)
        self.assertEqual(absolute_paths_in(report), [])


class ShownPaths(unittest.TestCase):
    def test_each_kind_of_path(self):
        repo = runner.SOURCE_DIR
        self.assertEqual(shown_path(os.path.join(repo, "validation", "study"), "/elsewhere"), "validation/study")
        self.assertEqual(shown_path("/elsewhere/out/a/b.csv", "/elsewhere/out"), "a/b.csv")
        self.assertEqual(shown_path("/opt/bin/floatsph", "/elsewhere/out"), "floatsph")
        text = "see %s/x.csv and %s/y, not %s2/z" % (repo, "/elsewhere/out", repo)
        self.assertEqual(without_absolute_paths(text, "/elsewhere/out"),
                         "see x.csv and y, not %s2/z" % repo)


if __name__ == "__main__":
    unittest.main()
