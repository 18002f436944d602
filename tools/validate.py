#!/usr/bin/python3
"""Run the study's cases (configs/paper/*.yaml) and the wave cases and compare with references.

  /usr/bin/python3 tools/validate.py [--level coarse|study|fine] [--variants modern,paper]
                                     [--out validation] [--threads N] [CASE ...]

Writes OUT/LEVEL/VARIANT/CASE/ (the run, series.csv, PNG plots, metrics.json)
and OUT/LEVEL/REPORT.md with one table per variant. Variants: `paper` (the
study's scheme as configs/paper states it), `paper_interval1`, `modern`
(floatsph's scheme, see floatsph_validation/variants.py). Simulations run one
at a time with --threads 1 unless --threads says otherwise."""
import argparse
import json
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

from floatsph_validation import cases, runner, variants  # noqa: E402
from floatsph_validation.shown_paths import shown_path, without_absolute_paths  # noqa: E402


def fmt(v):
    return cell(cases._fmt(v))


def cell(text):
    """Markdown table cell: a literal | would split the cell."""
    return str(text).replace("|", "\\|")


def run_and_analyse(binary, case, level, out_root, threads, extra_sets=(), dp=None, tag=None, rerun=True):
    dp = dp if dp is not None else cases.dp_for(case, level)
    out_dir = os.path.join(out_root, tag or case)
    scene = cases.scene_path(case)
    sets = ["fluid.dp=%g" % dp] + list(extra_sets)
    if rerun or runner.read_summary(out_dir) is None:
        rc, secs = runner.run_case(binary, scene, out_dir, sets, threads)
    else:
        rc, secs = 0, float("nan")
    summary = runner.read_summary(out_dir)
    res = dict(case=case, level=level, dp=dp, sets=sets, rc=rc, out_dir=out_dir)
    if summary is None:
        res.update(status="no summary.json (rc %d)" % rc, rows=[], wall=secs, particles=None)
        return res
    parts = summary.get("particles", {})
    res.update(status=summary.get("status"), message=summary.get("message", ""),
               wall=summary.get("wall_seconds", secs), particles=sum(parts.get(k, 0) for k in ("fluid", "wall", "body")) if parts else None,
               particles_by_kind=parts, steps=summary.get("steps"), sim_time=summary.get("sim_time"))
    try:
        res["rows"] = cases.analyse(case, out_dir, summary, dp)
    except Exception as e:  # noqa: BLE001
        res["rows"] = []
        res["status"] = "%s; analysis failed: %r" % (res["status"], e)
    written = dict(res, out_dir=shown_path(out_dir, out_dir))
    with open(os.path.join(out_dir, "metrics.json"), "w") as f:
        f.write(without_absolute_paths(json.dumps(written, indent=1, default=str), out_dir) + "\n")
    return res


def _variant_table(variant, results):
    lines = ["## Variant `%s`" % variant, "",
             "| case | dp (m) | particles | wall (s) | status | metric | reference | ours | error | target | met |",
             "|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in results:
        rows = r["rows"] or [dict(metric="(no metric)", reference="", ours=None, error=None, target="", met=None)]
        for i, m in enumerate(rows):
            head = ("%s | %g | %s | %.1f | %s" % (r["case"], r["dp"], r["particles"], r["wall"], r["status"])
                    if i == 0 else " | | | | ")
            met = {True: "yes", False: "**no**", None: "—"}[m["met"]]
            lines.append("| %s | %s | %s | %s | %s | %s | %s |" % (head, cell(m["metric"]), fmt(m["reference"]),
                                                                  fmt(m["ours"]), fmt(m["error"]), cell(m["target"]), met))
    total = sum(r["wall"] for r in results if isinstance(r.get("wall"), (int, float)))
    lines += ["", "Total wall time of this variant: %.0f s (%.1f min)." % (total, total / 60), "",
              "### Notes (`%s`)" % variant, ""]
    for r in results:
        for m in r["rows"]:
            if m.get("note"):
                lines.append("- **%s** — %s: %s" % (r["case"], m["metric"], m["note"]))
        if r.get("message"):
            lines.append("- **%s** — run message: %s" % (r["case"], r["message"]))
    return lines + [""]


def write_report(path, level, by_variant, binary, threads):
    lines = ["# floatsph validation report — level `%s`" % level, "",
             "Binary: `%s`; each case run alone with `--threads %d`. Variants: %s (see tools/floatsph_validation/"
             "variants.py: `paper` is the study's scheme as configs/paper states it; `modern` is floatsph's)."
             % (shown_path(binary, os.path.dirname(path)), threads, ", ".join("`%s`" % v for v in by_variant)), ""]
    for v, results in by_variant.items():
        lines += _variant_table(v, results)
    lines += ["## Not measured", "",
              "- Forced wedges: the free surface in (x/Vt, z/Vt) is plotted (self_similar_surface.png), "
              "its collapse is not scored.",
              "- Free-fall wedge: keel pressure comes from fixed probes on the keel line (a probe cannot ride on a body); "
              "the study's two times are not at hand, so the pressure field is plotted at two moments the flow defines "
              "(pressure_fields.png) and its peaks are reported, not scored.",
              "- Cylinder entry: free-surface snapshots are plotted (snapshots.png), not scored.",
              "- Forced exit: no public data; symmetry and layer thickness are reported, not scored.",
              "- Waves: the piston flume and the forced-heave box only; the flap with active absorption, "
              "the response in waves and the sixty-period runs have their own tools (README).",
              "", "Per-case folders (LEVEL/VARIANT/CASE) hold series.csv, PNG plots (reference laid over), "
              "metrics.json and the run itself."]
    with open(path, "w") as f:
        f.write(without_absolute_paths("\n".join(lines), os.path.dirname(path)) + "\n")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("cases", nargs="*", help="case names (default: all): " + ", ".join(cases.CASES))
    ap.add_argument("--level", default="coarse", choices=["coarse", "study", "fine"])
    ap.add_argument("--variants", default="modern,paper", help="comma list of " + ", ".join(variants.VARIANTS))
    ap.add_argument("--out", default="validation")
    ap.add_argument("--binary", default=None)
    ap.add_argument("--threads", type=int, default=1)
    ap.add_argument("--set", action="append", default=[], dest="sets", help="extra --set for every run")
    ap.add_argument("--no-run", action="store_true", help="analyse existing outputs only")
    a = ap.parse_args()
    names = a.cases or list(cases.CASES)
    for n in names:
        if n not in cases.CASES:
            raise SystemExit("unknown case %s (known: %s)" % (n, ", ".join(cases.CASES)))
    vlist = a.variants.split(",")
    for v in vlist:
        if v not in variants.VARIANTS:
            raise SystemExit("unknown variant %s (known: %s)" % (v, ", ".join(variants.VARIANTS)))
    binary = runner.find_binary(a.binary)
    by_variant = {}
    for v in vlist:
        root = os.path.join(a.out, a.level, v)
        os.makedirs(root, exist_ok=True)
        known = {}
        for n in names:
            print("[validate] %s (%s) at dp = %g ..." % (n, v, cases.dp_for(n, a.level)), flush=True)
            r = run_and_analyse(binary, n, a.level, root, a.threads,
                                variants.VARIANTS[v] + cases.case_sets(n, v) + a.sets,
                                rerun=not a.no_run)
            print("[validate]   %s, %.1f s, %s particles" % (r["status"], r["wall"], r["particles"]), flush=True)
            for m in r["rows"]:
                print("[validate]   %s: ours %s ref %s err %s met %s" % (m["metric"][:60], fmt(m["ours"]),
                                                                        fmt(m["reference"]), fmt(m["error"]), m["met"]))
            known[n] = r
        # Merge with earlier results of the other cases of this level and variant
        for n in cases.CASES:
            p = os.path.join(root, n, "metrics.json")
            if n not in known and os.path.isfile(p):
                with open(p) as f:
                    known[n] = json.load(f)
        by_variant[v] = [known[n] for n in cases.CASES if n in known]
    path = os.path.join(a.out, a.level, "REPORT.md")
    write_report(path, a.level, by_variant, binary, a.threads)
    print("[validate] wrote %s" % path)
    return 0


if __name__ == "__main__":
    sys.exit(main())
