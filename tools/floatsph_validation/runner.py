"""Running the floatsph binary and reading its outputs."""
import csv
import json
import math
import os
import shutil
import subprocess
import time

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
SOURCE_DIR = os.path.abspath(os.path.join(HERE, "..", ".."))
REFERENCE_DIR = os.path.join(SOURCE_DIR, "tests", "reference")
CONFIG_DIR = os.path.join(SOURCE_DIR, "configs", "paper")


def find_binary(explicit=None):
    """The floatsph binary: --binary, $FLOATSPH_BINARY, or a build folder."""
    cands = [explicit, os.environ.get("FLOATSPH_BINARY")]
    for b in ("build",):
        cands.append(os.path.join(SOURCE_DIR, b, "floatsph"))
        cands.append(os.path.join(SOURCE_DIR, b, "coupling", "floatsph"))
    for c in cands:
        if c and os.path.isfile(c) and os.access(c, os.X_OK) and os.path.getsize(c) > 100000:
            return c
    raise SystemExit("floatsph binary not found: build it or pass --binary")


def run_case(binary, scene, out_dir, sets=(), threads=1, log=None):
    """Run one scene into a fresh out_dir. Returns (returncode, seconds)."""
    if os.path.isdir(out_dir):
        shutil.rmtree(out_dir)
    os.makedirs(os.path.dirname(os.path.abspath(out_dir)), exist_ok=True)
    cmd = [binary, "run", scene, "--out", out_dir, "--threads", str(threads)]
    for s in sets:
        cmd += ["--set", s]
    t0 = time.time()
    log_path = out_dir.rstrip("/") + ".log"
    with open(log_path, "w") as f:
        f.write(" ".join(cmd) + "\n")
        f.flush()
        rc = subprocess.call(cmd, stdout=f, stderr=subprocess.STDOUT)
    os.makedirs(out_dir, exist_ok=True)
    shutil.move(log_path, os.path.join(out_dir, "run.log"))
    return rc, time.time() - t0


def filled_level(scene):
    """The still-water level the fluid stands at: the highest box block's top
    as the lattice fills it, with whole layers of dp above the tank floor
    (nodes floor + (i + 1/2) dp up to the top, sph/lattice.h): 0.25 m at dp
    0.02 fills 13 layers, to 0.26 m."""
    dp = scene["fluid"]["dp"]
    floor = scene["domain"]["tank"]["min"][-1]
    tops = [blk["box"]["max"][-1] for blk in scene["fluid"]["blocks"] if "box" in blk]
    return max(floor + (math.floor((top - floor) / dp - 0.5 + 1e-9) + 1) * dp for top in tops)


def read_summary(out_dir):
    p = os.path.join(out_dir, "summary.json")
    if not os.path.isfile(p):
        return None
    with open(p) as f:
        return json.load(f)


def read_bodies(out_dir):
    """bodies.csv as {body_name: {column: np.array}}."""
    p = os.path.join(out_dir, "bodies.csv")
    out = {}
    if not os.path.isfile(p):
        return out
    with open(p) as f:
        r = csv.DictReader(f)
        for row in r:
            d = out.setdefault(row["body"], {})
            for k, v in row.items():
                if k == "body":
                    continue
                d.setdefault(k, []).append(float(v))
    return {b: {k: np.array(v) for k, v in d.items()} for b, d in out.items()}


def read_probes(out_dir):
    p = os.path.join(out_dir, "probes.csv")
    if not os.path.isfile(p):
        return {}
    with open(p) as f:
        r = csv.DictReader(f)
        cols = {k: [] for k in r.fieldnames}
        for row in r:
            for k in cols:
                try:
                    cols[k].append(float(row[k]))
                except (TypeError, ValueError):
                    cols[k].append(float("nan"))
    return {k: np.array(v) for k, v in cols.items()}


def read_two_columns(path):
    rows = []
    with open(path) as f:
        for line in f:
            line = line.strip()
            if not line or line[0].isalpha():
                continue
            a, b = line.split(",")[:2]
            rows.append((float(a), float(b)))
    rows.sort()
    return np.array(rows)


def write_csv(path, header, columns):
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(header)
        for row in zip(*columns):
            w.writerow(["%.9g" % v for v in row])


def run_unless_done(binary, scene, out_dir, sets=(), threads=1, reuse=False):
    """run_case, unless reuse and out_dir already holds a finished run; a
    failed run stops the calling tool (SystemExit naming its log)."""
    done = read_summary(out_dir) if reuse else None
    if done and done.get("status") == "ok":
        return False
    rc, _ = run_case(binary, scene, out_dir, sets, threads)
    if rc != 0:
        raise SystemExit("%s: floatsph exited %d (see %s/run.log)" % (out_dir, rc, out_dir))
    return True
