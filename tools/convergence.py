#!/usr/bin/python3
"""Run time against error: each case at three resolutions, with the paper
preset (coupling interval 10, the study's), the paper preset with coupling
interval 1, and the modern preset.

  /usr/bin/python3 tools/convergence.py [--base coarse|study] [--factors 2,1.41421,1] [--out validation/convergence]
                                        [--variants paper,paper_interval1,modern] [--dps CASE=DP1,DP2,...]
                                        [--jobs N] [--case-set CASE:KEY=VALUE] [CASE ...]

dp = base dp x factor, or the list --dps gives for that case; --jobs runs
that many simulations at a time (the costliest first). Writes OUT/CONVERGENCE.md, OUT/convergence.csv and
OUT/CASE_error_vs_time.png. The error per case is cases.primary_error
(against the case's reference); where a case has no reference data (the
forced exit) or no finite error, the error is the RMS difference of its
main time series against the finest run of the same variant, and the table
says so."""
import argparse
import math
from concurrent.futures import ThreadPoolExecutor
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

import numpy as np  # noqa: E402
import matplotlib  # noqa: E402

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from floatsph_validation import cases, runner, variants  # noqa: E402
from floatsph_validation.shown_paths import without_absolute_paths  # noqa: E402
from validate import run_and_analyse  # noqa: E402

VARIANTS = variants.VARIANTS

# Cases whose body moves as prescribed: the coupling interval changes nothing.
PRESCRIBED_KINDS = ("wedge_forced", "cylinder_exit")

# Series compared against the finest run when there is no reference data.
SERIES = {"cylinder_exit": ("t", "layer_over_top"), "wedge_forced": ("t", "Fz"),
          "wedge_free_fall": ("t", "V_down"), "cylinder_entry": ("T_sqrt_g_over_D", "penetration_over_D"),
          "buoyant": ("t", "z")}


def read_series(out_dir, xk, yk):
    import csv
    p = os.path.join(out_dir, "series.csv")
    if not os.path.isfile(p):
        return None
    xs, ys = [], []
    with open(p) as f:
        for r in csv.DictReader(f):
            try:
                x, y = float(r[xk]), float(r[yk])
            except (KeyError, ValueError):
                continue
            if np.isfinite(x) and np.isfinite(y):
                xs.append(x)
                ys.append(y)
    return np.array(xs), np.array(ys)


def series_rms(a, b):
    if a is None or b is None or len(a[0]) < 2 or len(b[0]) < 2:
        return float("nan")
    lo, hi = max(a[0][0], b[0][0]), min(a[0][-1], b[0][-1])
    x = np.linspace(lo, hi, 200)
    return float(np.sqrt(np.mean((np.interp(x, *a) - np.interp(x, *b)) ** 2)))


def order_from(dps, errs):
    d = np.array(dps, float)
    e = np.abs(np.array(errs, float))
    ok = np.isfinite(e) & (e > 0)
    if ok.sum() < 2:
        return float("nan")
    return float(np.polyfit(np.log(d[ok]), np.log(e[ok]), 1)[0])


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("cases", nargs="*")
    ap.add_argument("--base", default="coarse", choices=["coarse", "study"])
    ap.add_argument("--factors", default="2,1.41421356,1")
    ap.add_argument("--variants", default=",".join(VARIANTS))
    ap.add_argument("--out", default="validation/convergence")
    ap.add_argument("--binary", default=None)
    ap.add_argument("--threads", type=int, default=1)
    ap.add_argument("--set", action="append", default=[], dest="sets")
    ap.add_argument("--no-run", action="store_true")
    ap.add_argument("--dps", action="append", default=[],
                    help="CASE=DP1,DP2,...: this case's resolutions, instead of base dp x factors (repeatable)")
    ap.add_argument("--jobs", type=int, default=1, help="runs at a time (each with --threads)")
    ap.add_argument("--case-set", action="append", default=[], dest="case_sets",
                    help="CASE:KEY=VALUE: an extra --set for this case's runs only (repeatable)")
    a = ap.parse_args()
    case_sets = {}
    for spec in a.case_sets:
        name, _, kv = spec.partition(":")
        if name not in cases.CASES or "=" not in kv:
            ap.error("--case-set %s: expected CASE:KEY=VALUE with CASE one of %s" % (spec, ", ".join(cases.CASES)))
        case_sets.setdefault(name, []).append(kv)
    case_dps = {}
    for spec in a.dps:
        name, _, values = spec.partition("=")
        if name not in cases.CASES or not values:
            ap.error("--dps %s: expected CASE=DP1,DP2,... with CASE one of %s" % (spec, ", ".join(cases.CASES)))
        case_dps[name] = sorted((float(x) for x in values.split(",")), reverse=True)
    names = a.cases or list(cases.CASES)
    factors = sorted((float(f) for f in a.factors.split(",")), reverse=True)
    variants = a.variants.split(",")
    binary = runner.find_binary(a.binary)
    os.makedirs(a.out, exist_ok=True)
    table = []
    plan = []  # (case, variant, dp), finest last within each (case, variant)
    for case in names:
        kind = cases.CASES[case]["kind"]
        dps = case_dps.get(case) or [cases.dp_for(case, a.base) * f for f in factors]
        for v in variants:
            if v == "paper_interval1" and kind in PRESCRIBED_KINDS:
                continue  # a prescribed body ignores the coupling interval: the same run as `paper`
            plan += [(case, v, dp) for dp in dps]

    def one(item):
        case, v, dp = item
        print("[convergence] %s %s dp = %g" % (case, v, dp), flush=True)
        r = run_and_analyse(binary, case, a.base, a.out, a.threads, VARIANTS[v] + cases.case_sets(case, v) + a.sets + case_sets.get(case, []), dp=dp,
                            tag="%s/%s/dp_%g" % (case, v, dp), rerun=not a.no_run)
        return dict(dp=dp, wall=r["wall"], particles=r["particles"], status=r["status"],
                    err=cases.primary_error(case, r["rows"]), published=cases.published_difference(case, r["rows"]),
                    out_dir=r["out_dir"])

    # The costliest runs first, so parallel jobs end together.
    order = sorted(range(len(plan)), key=lambda i: plan[i][2])
    with ThreadPoolExecutor(max_workers=max(1, a.jobs)) as pool:
        done = dict(zip(order, pool.map(one, [plan[i] for i in order])))
    for case in names:
        kind = cases.CASES[case]["kind"]
        for v in variants:
            runs = [done[i] for i, (c, vv, _) in enumerate(plan) if c == case and vv == v]
            if not runs:
                continue
            xk, yk = SERIES[kind]
            finest = read_series(runs[-1]["out_dir"], xk, yk)
            against = "reference"
            if kind == "cylinder_exit" or not all(np.isfinite(x["err"]) for x in runs[:-1]):
                against = "finest run (dp %g), RMS of %s" % (runs[-1]["dp"], yk)
                for x in runs:
                    x["err"] = series_rms(read_series(x["out_dir"], xk, yk), finest)
                p = order_from([x["dp"] for x in runs[:-1]], [x["err"] for x in runs[:-1]])
            else:
                p = order_from([x["dp"] for x in runs], [x["err"] for x in runs])
            for x in runs:
                table.append(dict(case=case, variant=v, against=against, order=p, **x))
    csv_lines = ["case,variant,dp,particles,wall_seconds,error,against,observed_order,difference_from_published,status"]
    for t in table:
        csv_lines.append("%s,%s,%g,%s,%.2f,%.6g,\"%s\",%.3g,%.6g,%s" % (t["case"], t["variant"], t["dp"], t["particles"],
                                                                        t["wall"], t["err"], t["against"], t["order"],
                                                                        t["published"], t["status"]))
    with open(os.path.join(a.out, "convergence.csv"), "w") as f:
        f.write(without_absolute_paths("\n".join(csv_lines), a.out) + "\n")
    lines = ["# Run time against error", "",
             "Each run alone with `--threads %d`; dp = %s dp x (%s). Error: the case's first scored metric "
             "(validate.py) against its reference, or against the finest run where stated. Observed order: "
             "slope of log|error| against log dp (against the finest run: over the two coarser runs). "
             "Published: the RMS difference from the published numerical curve (delta+-SPH, Sun et al.) "
             "where the case has one. %s"
             % (a.threads, a.base, ", ".join("%g" % f for f in factors),
                ("Resolutions set per case: %s. " % "; ".join("%s dp %s" % (c, ", ".join("%g" % x for x in d))
                                                           for c, d in case_dps.items()) if case_dps else "") +
                ("Per case: %s. " % "; ".join("%s %s" % (c, ", ".join(v)) for c, v in case_sets.items()) if case_sets else "") +
                ("%d runs at a time (wall times include sharing the machine)." % a.jobs if a.jobs > 1 else "")), "",
             "| case | variant | dp (m) | particles | wall (s) | error | against | observed order | published | status |",
             "|---|---|---|---|---|---|---|---|---|---|"]
    for t in table:
        lines.append("| %s | %s | %g | %s | %.1f | %.4g | %s | %.2f | %s | %s |" % (
            t["case"], t["variant"], t["dp"], t["particles"], t["wall"], t["err"], t["against"], t["order"],
            "%.4g" % t["published"] if np.isfinite(t["published"]) else "—", t["status"]))
    with open(os.path.join(a.out, "CONVERGENCE.md"), "w") as f:
        f.write(without_absolute_paths("\n".join(lines), a.out) + "\n")
    for case in names:
        fig, ax = plt.subplots(figsize=(6, 4))
        for v in variants:
            rs = [t for t in table if t["case"] == case and t["variant"] == v]
            w = [t["wall"] for t in rs]
            e = [abs(t["err"]) for t in rs]
            ax.loglog(w, e, "o-", label=v)
            pub = [t["published"] for t in rs]
            if all(np.isfinite(pub)):
                ax.loglog(w, pub, "s--", label=v + ": difference from delta+-SPH's curve")
            for t in rs:
                ax.annotate("%g" % t["dp"], (t["wall"], abs(t["err"])), fontsize=6)
        ax.set_xlabel("wall time (s, 1 thread)")
        ax.set_ylabel("|error|")
        ax.set_title(case + " (" + (rs[0]["against"] if rs else "") + ")", fontsize=8)
        ax.legend(fontsize=7)
        fig.tight_layout()
        fig.savefig(os.path.join(a.out, "%s_error_vs_time.png" % case), dpi=110)
        plt.close(fig)
    print("[convergence] wrote %s" % os.path.join(a.out, "CONVERGENCE.md"))
    return 0


if __name__ == "__main__":
    sys.exit(main())
