#!/usr/bin/env python3
"""The summary of bench/seeds.sh: one row per seed and evaluation, the min,
median and max of every metric over them, and whether each target of the
config holds on every seed (every evaluation of every seed).

    seeds_summary.py OUT_DIR TARGETS    (TARGETS: quickstart|unmasked|dynamic|none)

Reads OUT_DIR/planners/<planner>/report.json and
OUT_DIR/seed_<S>/eval_<best|latest>_<sampled|greedy>/report.json (the
reports of `swarmrl eval`). The targets are those of docs/results.md,
"Seeds"; a missing figure (no COMPLETE mission, no failure) fails its target.
"""
import json
import math
import os
import re
import statistics
import sys


def load(path):
    with open(path) as f:
        return json.load(f)


def cross(report, group):
    """The group's CROSS share; None when no move of it was counted (eval
    reports all shares 0 then)."""
    load = report["wind_load"][group]
    return load["CROSS"] if load["HEAD"] + load["CROSS"] + load["TAIL"] > 0 else None


def metrics(report):
    return {
        "coverage": report["full_coverage_rate"],
        "crash": report["crash_rate"],
        "steps": report["mean_steps_complete"],
        "cross_bad": cross(report, "bad"),
        "cross_good": cross(report, "good"),
        "availability": report.get("availability"),
        "after_failure": report.get("full_coverage_rate_after_failure"),
        "loss_bad": report.get("mean_condition_loss_bad"),
    }


def at_least(v, bound):
    return v is not None and bound is not None and v >= bound - 1e-12


def at_most(v, bound):
    return v is not None and bound is not None and v <= bound + 1e-12


def plus(a, b):
    return None if a is None else a + b


def times(a, b):
    return None if a is None else a * b


def label(text, value):
    return text % ("n/a" if value is None else "%.3f" % value)


def planner(planners, name):
    if name not in planners:
        sys.exit("seeds_summary.py: the targets need %s's evaluation, which this directory "
                 "lacks (run bench/seeds.sh with these --targets without --summary-only)" % name)
    return planners[name]


def targets_of(name, planners):
    """(label, test(metrics) -> bool) per target, with the planners' figures."""
    if name == "quickstart":
        p = planner(planners, "baseline-wind")
        return [
            ("full coverage >= 0.98", lambda m: at_least(m["coverage"], 0.98)),
            (label("steps <= 1.15x baseline-wind (%s)", times(p["steps"], 1.15)),
             lambda m: at_most(m["steps"], times(p["steps"], 1.15))),
            (label("CROSS bad >= planner's - 0.03 (%s)", plus(p["cross_bad"], -0.03)),
             lambda m: at_least(m["cross_bad"], plus(p["cross_bad"], -0.03))),
            (label("CROSS good <= planner's + 0.05 (%s)", plus(p["cross_good"], 0.05)),
             lambda m: at_most(m["cross_good"], plus(p["cross_good"], 0.05))),
        ]
    if name == "unmasked":
        return [
            ("full coverage >= 0.92", lambda m: at_least(m["coverage"], 0.92)),
            ("crash rate <= 0.03", lambda m: at_most(m["crash"], 0.03)),
            ("CROSS bad - good >= 0.3",
             lambda m: m["cross_good"] is not None
             and at_least(m["cross_bad"], plus(m["cross_good"], 0.3))),
        ]
    if name == "dynamic":
        p = planner(planners, "baseline-replan")
        return [
            (label("availability > baseline-replan's (%s)", p["availability"]),
             lambda m: at_least(m["availability"], plus(p["availability"], 1e-9))),
            (label("full coverage >= replan's - 0.03 (%s)", plus(p["coverage"], -0.03)),
             lambda m: at_least(m["coverage"], plus(p["coverage"], -0.03))),
            ("coverage after a failure >= 0.80", lambda m: at_least(m["after_failure"], 0.80)),
            (label("condition lost by bad UAVs < replan's (%s)", p["loss_bad"]),
             lambda m: at_most(m["loss_bad"], plus(p["loss_bad"], -1e-9))),
        ]
    return []


COLUMNS = ["coverage", "crash", "steps", "cross_bad", "cross_good", "availability",
           "after_failure", "loss_bad"]


def fmt(v):
    if v is None or (isinstance(v, float) and math.isnan(v)):
        return "n/a"
    return "%.3f" % v


def main():
    if len(sys.argv) != 3:
        sys.exit("usage: seeds_summary.py OUT_DIR quickstart|unmasked|dynamic|none")
    out, target_name = sys.argv[1], sys.argv[2]
    planners = {}
    pdir = os.path.join(out, "planners")
    for name in sorted(os.listdir(pdir)) if os.path.isdir(pdir) else []:
        path = os.path.join(pdir, name, "report.json")
        if os.path.exists(path):
            planners[name] = metrics(load(path))
    rows = []  # (seed, mode, evaluation, metrics)
    seeds = sorted((int(m.group(1)), d) for d in os.listdir(out)
                   for m in [re.fullmatch(r"seed_(\d+)", d)] if m)
    for seed, d in seeds:
        mode_path = os.path.join(out, d, "mode")
        mode = open(mode_path).read().strip() if os.path.exists(mode_path) else "?"
        for ev in ("best_sampled", "best_greedy", "latest_sampled", "latest_greedy"):
            path = os.path.join(out, d, "eval_" + ev, "report.json")
            if os.path.exists(path):
                rows.append((seed, mode, ev, metrics(load(path))))
    if not rows:
        sys.exit("seeds_summary.py: no evaluation under %s yet" % out)

    print("| seed | training | evaluation | " + " | ".join(COLUMNS) + " |")
    print("|---" * (3 + len(COLUMNS)) + "|")
    for name, m in sorted(planners.items()):
        print("| | | %s | %s |" % (name, " | ".join(fmt(m[c]) for c in COLUMNS)))
    for seed, mode, ev, m in rows:
        print("| %d | %s | %s | %s |" % (seed, mode, ev, " | ".join(fmt(m[c]) for c in COLUMNS)))
    for label, pick in (("min", min), ("median", statistics.median), ("max", max)):
        cells = []
        for c in COLUMNS:
            vals = [m[c] for *_, m in rows if m[c] is not None and not math.isnan(m[c])]
            cells.append(fmt(pick(vals)) if vals else "n/a")
        print("| %s | | %d evaluations | %s |" % (label, len(rows), " | ".join(cells)))

    targets = targets_of(target_name, planners)
    if not targets:
        print("\ntargets: none for '%s'" % target_name)
        return
    n_seeds = len({seed for seed, *_ in rows})
    print()
    held = 0
    for label, test in targets:
        failing = sorted({"%d/%s" % (seed, ev) for seed, _, ev, m in rows if not test(m)})
        ok = not failing
        held += ok
        print("- %s: %s on every seed" % (label, "holds" if ok else "does NOT hold") +
              ("" if ok else " (fails: %s)" % ", ".join(failing)))
    print("\ntargets: %d of %d hold on all %d seeds (%d evaluations)"
          % (held, len(targets), n_seeds, len(rows)))


if __name__ == "__main__":
    main()
