#!/usr/bin/env python3
"""Wear-out failures per UAV from `swarmrl eval --log` episode logs.

`swarmrl eval` reports wear-out per mission (wearout_rate); tuning
configs/dynamic.pbtxt needs it per UAV: for the UAVs that started bad and
good, and within each class for those that flew mostly head- or tailwind
(aligned) and those that flew mostly crosswind. docs/results.md ("Dynamic
missions") quotes these figures.

A failure is a wear-out unless it is the mission's scheduled sudden failure
(the episode line's "sudden_failure" [uav, T], failing in step T); external
failures do not occur in `eval`. A move is a step with an action (>= 0) that
did not crash; its load class is that of the wind it flew (the old wind up to
and including a wind shift's step T).

Usage: bench/wear_breakdown.py LOG.jsonl [LOG.jsonl ...]
"""
import json
import sys

DELTA = [(0, 1), (1, 0), (0, -1), (-1, 0)]  # N, E, S, W
GROUPS = ["bad", "bad_mostly_aligned", "bad_mostly_cross", "good", "good_mostly_aligned", "good_mostly_cross"]


def breakdown(path):
    stats = {g: {"uavs": 0, "wearouts": 0, "loss": 0.0, "aligned": 0, "moves": 0} for g in GROUPS}
    missions = wearout_missions = 0
    with open(path) as f:
        for line in f:
            d = json.loads(line)
            if d["type"] == "episode":
                start = d["conditions"]
                n = len(start)
                good_at = d["scenario"]["good_condition"]
                sudden, wind, shift = d["sudden_failure"], d["wind"], d["wind_shift"]
                cond = list(start)
                wearout, aligned, moves = [False] * n, [0] * n, [0] * n
            elif d["type"] == "step":
                t = d["t"]
                w = wind if not shift or t <= shift[0] else shift[1:]
                for i in range(n):
                    a = d["actions"][i]
                    if a >= 0 and not d["crashed"][i]:
                        moves[i] += 1
                        aligned[i] += abs(DELTA[a][0] * w[0] + DELTA[a][1] * w[1]) > 0.5
                    if d["failed"][i] and not (sudden and sudden[0] == i and sudden[1] == t):
                        wearout[i] = True
                cond = d["conditions"]
            elif d["type"] == "end":
                missions += 1
                wearout_missions += any(wearout)
                for i in range(n):
                    cls = "good" if start[i] >= good_at - 1e-9 else "bad"
                    sub = cls + ("_mostly_aligned" if 2 * aligned[i] > moves[i] else "_mostly_cross")
                    for g in (cls, sub):
                        s = stats[g]
                        s["uavs"] += 1
                        s["wearouts"] += wearout[i]
                        s["loss"] += start[i] - cond[i]
                        s["aligned"] += aligned[i]
                        s["moves"] += moves[i]
    print(f"{path}: {missions} missions, {wearout_missions / max(missions, 1):.3f} with a wear-out")
    print(f"  {'group':<20} {'uavs':>5} {'worn out':>9} {'cond. loss':>10} {'aligned moves':>14} {'moves':>6}")
    for g in GROUPS:
        s = stats[g]
        if not s["uavs"]:
            continue
        u = s["uavs"]
        print(f"  {g:<20} {u:>5} {s['wearouts'] / u:>9.3f} {s['loss'] / u:>10.3f} "
              f"{s['aligned'] / u:>14.1f} {s['moves'] / u:>6.1f}")


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit("usage: bench/wear_breakdown.py LOG.jsonl [LOG.jsonl ...] (logs of swarmrl eval --log)")
    for p in sys.argv[1:]:
        breakdown(p)
