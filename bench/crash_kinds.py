#!/usr/bin/env python3
"""Crashed UAVs by ENV_SPEC's crash rule, from `swarmrl eval --log` episode logs.

`swarmrl eval` reports the crash rate per mission; telling what the crashes
are needs the rule that crashed each UAV (ENV_SPEC "Step", rule 2): a) its
target is outside the grid, b) its target is an obstacle, c) another UAV
not crashed by a or b has the same target, d) two UAVs swap cells.
docs/results.md ("Without the mask") quotes these figures.

Usage: bench/crash_kinds.py LOG.jsonl [LOG.jsonl ...]
"""
import json
import sys

DELTA = [(0, 1), (1, 0), (0, -1), (-1, 0)]  # N, E, S, W
KINDS = ["a: border", "b: obstacle", "c: same target", "d: swap"]


def kind(i, targets, positions, width, height, obstacles):
    t = targets[i]
    if not (0 <= t[0] < width and 0 <= t[1] < height):
        return KINDS[0]
    if t in obstacles:
        return KINDS[1]
    # An a or b crash has a target outside the grid or on an obstacle, so it
    # never shares this in-grid, free target.
    others = [j for j in range(len(targets)) if j != i and targets[j] is not None]
    if any(targets[j] == t for j in others):
        return KINDS[2]
    if any(t == positions[j] and targets[j] == positions[i] for j in others):
        return KINDS[3]
    return None


def crash_kinds(path):
    counts = dict.fromkeys(KINDS, 0)
    missions = crash_missions = 0
    with open(path) as f:
        for number, line in enumerate(f, 1):
            d = json.loads(line)
            if d["type"] == "episode":
                width, height = d["scenario"]["width"], d["scenario"]["height"]
                obstacles = {tuple(c) for c in d["obstacles"]}
                positions = [tuple(p) for p in d["starts"]]
                missions += 1
                crashed_here = False
            elif d["type"] == "step":
                targets = [
                    None if a < 0 else (p[0] + DELTA[a][0], p[1] + DELTA[a][1]) for a, p in zip(d["actions"], positions)
                ]
                for i, crashed in enumerate(d["crashed"]):
                    if crashed:
                        if targets[i] is None:
                            raise ValueError(f"{path}:{number}: UAV {i} crashed without an action")
                        k = kind(i, targets, positions, width, height, obstacles)
                        if k is None:
                            raise ValueError(f"{path}:{number}: UAV {i} crashed by none of ENV_SPEC's rules 2a-d")
                        counts[k] += 1
                        if not crashed_here:
                            crash_missions += 1
                            crashed_here = True
                positions = [tuple(p) for p in d["positions"]]
    return missions, crash_missions, counts


def main(paths):
    if not paths:
        sys.exit("usage: bench/crash_kinds.py LOG.jsonl [LOG.jsonl ...] (episode logs of swarmrl eval --log)")
    for path in paths:
        try:
            missions, crash_missions, counts = crash_kinds(path)
        except (OSError, ValueError, KeyError, IndexError, TypeError) as e:
            sys.exit(f"crash_kinds: {path}: not a readable swarmrl episode log ({type(e).__name__}: {e})")
        print(f"{path}: {missions} missions, {crash_missions} with a crash; crashed UAVs by rule:")
        for k in KINDS:
            print(f"  {k}: {counts[k]}")


if __name__ == "__main__":
    main(sys.argv[1:])
