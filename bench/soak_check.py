#!/usr/bin/env python3
"""What must hold after bench/soak.sh, checked on its output directory.

Prints one line per check (ok / FAIL and the figures), then the last line,
`soak: PASS ...` or `soak: FAIL ...`; exit 0 only on PASS. The checks:
rows (progress.csv, result.jsonl, TensorBoard events: iterations 1..N, each
once), agent-steps (sampled = trained + dropped by reason), checkpoints (each loads: counted by soak.sh with `swarmrl eval`),
resources (learner and actors: resident memory, threads and open files, the
last quarter's median at most 10% above the first quarter's), coverage
(within 0.03 of the undisturbed run's), the rogue (its fragments dropped,
counted by `dropped_config_hash`, or with security nothing of it seen), and
every process ending by itself.
"""
import argparse
import csv
import glob
import json
import math
import os
import statistics
import struct
import sys


def tfrecord_steps(path):
    """Steps of the Event records of a TensorBoard events file (no library:
    TFRecord framing, then the Event proto's field 2, step, a varint)."""
    steps = []
    with open(path, "rb") as f:
        data = f.read()
    at = 0
    while at + 12 <= len(data):
        (length,) = struct.unpack_from("<Q", data, at)
        record = data[at + 12 : at + 12 + length]
        at += 12 + length + 4
        if len(record) < length:
            raise ValueError(f"{path}: a record cut short at byte {at}")
        i, step, summary = 0, None, False
        while i < len(record):
            key, i = varint(record, i)
            field, wire = key >> 3, key & 7
            if wire == 0:
                value, i = varint(record, i)
                if field == 2:
                    step = value
            elif wire == 1:
                i += 8
            elif wire == 5:
                i += 4
            elif wire == 2:
                size, i = varint(record, i)
                summary = summary or field == 5
                i += size
            else:
                raise ValueError(f"{path}: wire type {wire}")
        if summary and step is not None:
            steps.append(step)
    return steps


def varint(b, i):
    shift = value = 0
    while True:
        byte = b[i]
        i += 1
        value |= (byte & 0x7F) << shift
        if byte < 0x80:
            return value, i
        shift += 7


def once_each(name, iterations):
    """ok, text: iterations are 1..N with none missing or doubled."""
    n = max(iterations) if iterations else 0
    seen = {}
    for it in iterations:
        seen[it] = seen.get(it, 0) + 1
    doubled = sorted(k for k, c in seen.items() if c > 1)
    missing = sorted(set(range(1, n + 1)) - set(seen))
    ok = n > 0 and not doubled and not missing
    text = f"{name}: {len(iterations)} rows, iterations 1..{n}"
    if doubled:
        text += f", doubled {doubled[:8]}{'...' if len(doubled) > 8 else ''}"
    if missing:
        text += f", missing {missing[:8]}{'...' if len(missing) > 8 else ''}"
    return ok, text, n


def growth(rows, role, column):
    """Median of the last quarter of the run over the first quarter's."""
    own = [r for r in rows if r["role"] == role and r[column] not in ("", None)]
    if len(own) < 8:
        return None
    t = [float(r["time_s"]) for r in own]
    start, end = min(t), max(t)
    quarter = (end - start) / 4
    first = [float(r[column]) for r in own if float(r["time_s"]) <= start + quarter]
    last = [float(r[column]) for r in own if float(r["time_s"]) >= end - quarter]
    if not first or not last or statistics.median(first) == 0:
        return None
    return statistics.median(last) / statistics.median(first) - 1


def step_accounting(out, progress):
    """ok, text: every agent-step the actors sampled is trained on or dropped
    for a reason (docs/design.md, "Agent-steps accounted"): each actor
    process's own counts (OUT/steps/*.steps) against the learner's step
    ledger (the last progress.csv row and run/step_ledger.csv)."""
    actors = {}  # incarnation -> (sampled, published, abandoned)
    for path in glob.glob(os.path.join(out, "steps", "*.steps")):
        with open(path) as f:
            fields = f.read().split()
        if len(fields) != 5:
            return False, f"agent-steps: {path} is not a whole count"
        actors[fields[0]] = tuple(int(x) for x in fields[2:])
    heard = {}
    try:
        with open(os.path.join(out, "run", "step_ledger.csv")) as f:
            for r in csv.DictReader(f):
                heard[r["incarnation"]] = int(r["heard_until"])
    except (OSError, KeyError, ValueError) as e:
        return False, f"agent-steps: run/step_ledger.csv: {e}"
    if not progress or "steps_trained" not in progress[-1]:
        return False, "agent-steps: no steps_* columns in progress.csv"
    last = {k: int(float(v)) for k, v in progress[-1].items() if k.startswith("steps_") or k == "timesteps_total"}
    problems = []
    strangers = sorted(set(heard) - set(actors))
    if strangers:
        problems.append(f"{len(strangers)} ledger sender(s) none of the actors")
    over = [i for i in heard if i in actors and heard[i] > actors[i][0] - actors[i][2]]
    if over:
        problems.append(f"{len(over)} sender(s) accounted beyond what they published")
    sampled = sum(a[0] for a in actors.values())
    abandoned = sum(a[2] for a in actors.values())
    if any(a[0] < a[1] + a[2] for a in actors.values()):
        problems.append("an actor counted more published and abandoned than sampled")
    # Written before each fragment goes out and after: what a killed actor
    # had in flight counts as published (the learner may have heard it).
    published = sampled - abandoned
    undelivered = sum(a[0] - a[2] - heard.get(i, 0) for i, a in actors.items())
    reasons = {
        "trained": last["steps_trained"],
        "stale": last["steps_dropped_stale"],
        "other_learner": last["steps_dropped_other_learner"],
        "pending_at_end": last["steps_pending"],
        "lost_in_transit": last["steps_lost_in_transit"],
        "lost_before_heard": last["steps_lost_before_heard"],
        "lost_in_restart": last["steps_lost_in_restart"],
        "in_flight_at_exit": undelivered,
    }
    if published != sum(reasons.values()):
        problems.append(f"published {published} != the reasons' sum {sum(reasons.values())}")
    if last["steps_trained"] != last["timesteps_total"]:
        problems.append(f"steps_trained {last['steps_trained']} != timesteps_total {last['timesteps_total']}")
    if last["steps_senders_forgotten"]:
        problems.append(f"{last['steps_senders_forgotten']} senders forgotten")
    text = (f"agent-steps: sampled {sampled} by {len(actors)} actor processes = trained {reasons['trained']} + "
            + " + ".join(f"{k} {v}" for k, v in reasons.items() if k != "trained")
            + f" + abandoned {abandoned}; duplicates dropped {last['steps_dropped_duplicate']}")
    if problems:
        text += " (" + "; ".join(problems) + ")"
    return not problems, text


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", required=True)
    ap.add_argument("--minutes", type=float, required=True)
    ap.add_argument("--reference", required=True, help="undisturbed full coverage, or nan")
    ap.add_argument("--checkpoints", required=True, help="LOADED/TOTAL")
    ap.add_argument("--stopped", type=int, required=True, help="1: every actor stopped by itself")
    ap.add_argument("--learner-rc", type=int, required=True)
    ap.add_argument("--faults", type=int, default=1)
    a = ap.parse_args()
    out = a.out
    checks = []  # (ok, text)

    # Rows.
    progress = []
    try:
        with open(os.path.join(out, "run", "progress.csv")) as f:
            progress = list(csv.DictReader(f))
    except OSError as e:
        checks.append((False, f"progress.csv: {e}"))
    ok, text, n = once_each("progress.csv", [int(r["training_iteration"]) for r in progress])
    checks.append((ok, text))
    results = []
    try:
        with open(os.path.join(out, "run", "result.jsonl")) as f:
            results = [json.loads(line) for line in f if line.strip()]
    except (OSError, ValueError) as e:
        checks.append((False, f"result.jsonl: {e}"))
    checks.append(once_each("result.jsonl", [int(r["training_iteration"]) for r in results])[:2])
    steps = []
    events = sorted(glob.glob(os.path.join(out, "run", "events.out.tfevents.*")))
    try:
        for path in events:
            steps += tfrecord_steps(path)
        ok, text, _ = once_each(f"TensorBoard ({len(events)} files)", steps)
        checks.append((ok, text))
    except (OSError, ValueError) as e:
        checks.append((False, f"TensorBoard: {e}"))

    checks.append(step_accounting(out, progress))

    # Checkpoints.
    loaded, total = (int(x) for x in a.checkpoints.split("/"))
    checks.append((total > 0 and loaded == total, f"checkpoints: {loaded} of {total} load"))

    # Resources.
    with open(os.path.join(out, "resources.tsv")) as f:
        rows = list(csv.DictReader(f, delimiter="\t"))
    figures = []
    resource_ok = True
    for role in ("learner", "actor0", "actor1"):
        for column in ("rss_kb", "threads", "fds"):
            g = growth(rows, role, column)
            if g is None:
                resource_ok = False
                figures.append(f"{role} {column} n/a")
                continue
            resource_ok = resource_ok and g <= 0.10
            figures.append(f"{role} {column} {g * 100:+.1f}%")
    checks.append((resource_ok, "resources (last quarter / first quarter - 1, at most +10%): " + ", ".join(figures)))

    # Coverage against the undisturbed run.
    coverage = math.nan
    try:
        with open(os.path.join(out, "eval", "report.json")) as f:
            coverage = json.load(f)["full_coverage_rate"]
    except (OSError, ValueError, KeyError):
        pass
    reference = float(a.reference) if a.reference not in ("", "nan") else math.nan
    ok = not math.isnan(coverage) and not math.isnan(reference) and coverage >= reference - 0.03
    checks.append((ok, f"full coverage {coverage:.2f} (undisturbed {reference:.2f}, at most 0.03 below)"))

    # The rogue: its fragments counted as dropped, never trained.
    hashes = max((int(r.get("dropped_config_hash") or 0) for r in progress), default=0)
    others = max((int(r.get("dropped_other_learner") or 0) for r in progress), default=0)
    secured = os.path.isdir(os.path.join(out, "other-ca"))
    with open(os.path.join(out, "learner.log"), errors="replace") as f:
        learner_log = f.read()
    if secured:
        ok = hashes == 0 and "second learner" not in learner_log
        checks.append((ok, f"rogue (another CA): nothing seen (dropped_config_hash {hashes}, second learner "
                           f"{'logged' if 'second learner' in learner_log else 'not logged'})"))
    else:
        checks.append((hashes > 0, f"rogue: its fragments dropped, dropped_config_hash up to {hashes} per "
                                   f"iteration, dropped_other_learner {others}"))

    # Ending.
    checks.append((a.learner_rc == 0, f"learner finished by itself (exit {a.learner_rc})"))
    checks.append((a.stopped == 1, "every actor stopped by itself when the run ended" if a.stopped
                   else "an actor did not stop by itself"))

    faults = {}
    with open(os.path.join(out, "chaos.tsv")) as f:
        for r in csv.DictReader(f, delimiter="\t"):
            kind = r["fault"].split()[0]
            faults[kind] = faults.get(kind, 0) + 1
    if a.faults:
        injected = sum(v for k, v in faults.items() if k in ("actor_kill", "learner_kill", "link_down", "lossy",
                                                             "disk_full"))
        checks.append((injected > 0, f"faults injected: {injected}"))
    hang = faults.get("HANG:", 0)
    if hang:
        checks.append((False, "the learner hung"))

    for ok, text in checks:
        print(("ok    " if ok else "FAIL  ") + text)
    passed = all(ok for ok, _ in checks)
    kinds = " ".join(f"{k}={v}" for k, v in sorted(faults.items()))
    steps_total = progress[-1]["timesteps_total"] if progress else "0"
    print(f"soak: {'PASS' if passed else 'FAIL'} {a.minutes:g} min, {n} iterations, {steps_total} agent-steps, "
          f"faults: {kinds or 'none'}; checkpoints {a.checkpoints}; coverage {coverage:.2f} vs {reference:.2f}; "
          f"{sum(1 for ok, _ in checks if not ok)} check(s) failed")
    return 0 if passed else 1


if __name__ == "__main__":
    sys.exit(main())
