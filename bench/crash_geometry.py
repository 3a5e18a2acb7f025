#!/usr/bin/env python3
"""Where two UAVs collide: the same-target crashes (ENV_SPEC step rule 2c) of
`swarmrl eval --log FILE --log-obs` episode logs, by what each UAV saw.

`report.json`'s `crashed_uavs` says how many UAVs crashed under rule c. This
says what the two UAVs of each such collision saw in the observation they
chose their moves from (ENV_SPEC "Observation", read from the log, not
recomputed): whether the observed closest unvisited free cell (part 4) was
the same cell for both, and whether they were diagonal neighbours or two
cells apart in a line. docs/results.md ("Without the mask") quotes it.

Usage: bench/crash_geometry.py LOG.jsonl [LOG.jsonl ...]
"""
import collections
import json
import sys

DELTA = [(0, 1), (1, 0), (0, -1), (-1, 0)]  # N, E, S, W


def observations(line, number):
    if "obs" not in line:
        raise ValueError(f"line {number}: no 'obs' (log with --log-obs)")
    return line["obs"]


def collisions(path):
    counts = collections.Counter()
    for number, line in enumerate(open(path), 1):
        j = json.loads(line)
        if j["type"] == "episode":
            sc = j["scenario"]
            width, height, n = sc["width"], sc["height"], sc["num_uavs"]
            cells = width * height
            part4 = cells + 2 + 2 * (n - 1)  # after the map, own position, offsets
            sx, sy = max(width - 1, 1), max(height - 1, 1)
            obs = observations(j, number)
            positions = [tuple(p) for p in j["starts"]]
        elif j["type"] == "step":
            crashed, actions = j["crashed"], j["actions"]
            targets = [None if a < 0 else (positions[i][0] + DELTA[a][0], positions[i][1] + DELTA[a][1])
                       for i, a in enumerate(actions)]
            for i in range(n):
                for k in range(i + 1, n):
                    if not (crashed[i] and crashed[k] and targets[i] == targets[k]):
                        continue
                    seen = []
                    for u in (i, k):
                        o = obs[u]
                        own = (round(o[cells] * sx), round(o[cells + 1] * sy))
                        off = (round(o[part4] * sx), round(o[part4 + 1] * sy))
                        seen.append((own[0] + off[0], own[1] + off[1]) if off != (0, 0) else None)
                    dx = abs(positions[i][0] - positions[k][0])
                    dy = abs(positions[i][1] - positions[k][1])
                    counts["collisions"] += 1
                    counts["diagonal" if dx == 1 and dy == 1 else "two apart in a line"] += 1
                    if seen[0] is not None and seen[0] == seen[1]:
                        counts["both saw the same closest unvisited cell"] += 1
                        if seen[0] == targets[i]:
                            counts["... and it was the cell they collided in"] += 1
            positions = [tuple(p) for p in j["positions"]]
            obs = observations(j, number)
    return counts


def main():
    if len(sys.argv) < 2:
        sys.exit("usage: bench/crash_geometry.py LOG.jsonl [LOG.jsonl ...] "
                 "(episode logs of swarmrl eval --log FILE --log-obs)")
    total = collections.Counter()
    for path in sys.argv[1:]:
        try:
            total += collisions(path)
        except (OSError, ValueError, KeyError, IndexError, TypeError) as e:
            sys.exit(f"crash_geometry: {path}: not a swarmrl episode log with observations "
                     f"({type(e).__name__}: {e})")
    n = total["collisions"]
    print(f"same-target collisions (rule 2c, pairs of UAVs): {n}")
    for key in ["diagonal", "two apart in a line", "both saw the same closest unvisited cell",
                "... and it was the cell they collided in"]:
        share = f" ({total[key] / n:.0%})" if n else ""
        print(f"  {key}: {total[key]}{share}")


if __name__ == "__main__":
    main()
