#!/usr/bin/env python3
"""Why does configs/paper.pbtxt collapse? Trains variants of it, each RLlib
semantic switched alone and all of RLlib 1.x's together (docs/ppo.md), with
several seeds, and writes one table and the learning curves.

Each run trains `swarmrl train --local` (one sampling thread, so `--jobs 2`
runs two variants side by side on a 2-core machine) for --early minutes,
is evaluated on --episodes missions of --eval-seed (never trained on),
resumed to --minutes in all and evaluated again (latest and best
checkpoint). From progress.csv: the peak of the training full-coverage rate
(RLlib's smoothing over the last 100 episodes), the value loss and explained
variance at the end, and the mean training return at the coverage peak and at
the end (a rising return under falling coverage is the paper rewards'
lingering income, docs/results.md).

  bench/rllib_ablation.py --out runs/ablation            # 10 and 30 minutes, 2 seeds
  bench/rllib_ablation.py --out /tmp/a --early 2 --minutes 5 --seeds 1 --variants paper,rllib_1x
  bench/rllib_ablation.py --out runs/ablation --seeds 1 --first-seed 1 --variants paper,rllib_1x

Writes OUT/ablation.md (the table, with the command line) and
OUT/learning_curves.png (training full-coverage rate over wall time).
"""
import argparse
import concurrent.futures
import csv
import json
import os
import shlex
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

# name -> (what it is, --set overrides on configs/paper.pbtxt)
VARIANTS = {
    "paper": ("configs/paper.pbtxt as it is (RLlib >= 1.11 semantics)", []),
    "vf_value_change": ("value clipping of the change (RLlib <= 1.10)", ["ppo.vf_clip=VALUE_CHANGE"]),
    "env_steps": ("train_batch_size counts env steps (RLlib multi-agent default)", ["ppo.count_steps_by=ENV_STEPS"]),
    "terminal_max_steps": ("MAX_STEPS cut is terminal (RLlib 1.x, no soft_horizon)", ["ppo.max_steps_end=TERMINAL"]),
    "value_init_001": ("value output normc 0.01 (RLlib fcnet since Ray 1.2)", ["ppo.value_init_std=0.01"]),
    "fragment_200": ("rollout_fragment_length 200 (RLlib 1.x default)", ["actor.fragment_length=200"]),
    "rllib_1x": (
        "all of RLlib 1.x's choices together",
        [
            "ppo.vf_clip=VALUE_CHANGE",
            "ppo.count_steps_by=ENV_STEPS",
            "ppo.max_steps_end=TERMINAL",
            "ppo.value_init_std=0.01",
            "actor.fragment_length=200",
        ],
    ),
    "ray_1_10": (
        "Ray 1.10's three semantics (value clip, MAX_STEPS, value init); batch counting and fragment length,"
        " which are settings in every version, stay ours",
        ["ppo.vf_clip=VALUE_CHANGE", "ppo.max_steps_end=TERMINAL", "ppo.value_init_std=0.01"],
    ),
    "reward_scale": ("rewards x 0.01 before GAE (not RLlib: ppo.reward_scale)", ["ppo.reward_scale=0.01"]),
}


def run(cmd, log):
    with open(log, "a") as f:
        f.write("$ " + " ".join(shlex.quote(c) for c in cmd) + "\n")
        f.flush()
        return subprocess.run(cmd, stdout=f, stderr=subprocess.STDOUT, cwd=ROOT).returncode


def evaluate(a, ckpt, out, log):
    cmd = [a.swarmrl, "eval", "--config", a.config, "--policy", "checkpoint:" + ckpt, "--episodes",
           str(a.episodes), "--seed", str(a.eval_seed), "--out", out]
    if run(cmd, log) != 0:
        return None
    with open(os.path.join(out, "report.json")) as f:
        return json.load(f)


def metric(report, name):
    if report is None:
        return None
    v = report.get(name)
    if isinstance(v, dict):  # report.json may nest the policy's figures
        v = v.get("value")
    return v


def train_one(a, name, seed):
    # One learner thread: --jobs runs are side by side, one core each.
    sets = VARIANTS[name][1] + ["actor.num_actors=1", "trainer.iterations=0", "trainer.checkpoint_every=5",
                                "trainer.eval_episodes=0", "trainer.learner_threads=1"]
    run_name = f"{name}_s{seed}"
    run_dir = os.path.join(a.out, run_name)
    log = os.path.join(a.out, run_name + ".log")
    base = [a.swarmrl, "train", "--local", "--config", a.config, "--run", run_name, "--runs-dir", a.out,
            "--seed", str(seed)]
    for s in sets:
        base += ["--set", s]
    result = {"variant": name, "seed": seed, "error": None}
    if not os.path.exists(os.path.join(run_dir, "checkpoints", "latest.ckpt")):
        if run(base + ["--time-budget", str(a.early * 60)], log) != 0:
            result["error"] = f"training failed: {log}"
            return result
    early = evaluate(a, os.path.join(run_dir, "checkpoints", "latest.ckpt"), os.path.join(run_dir, "eval_early"), log)
    if run(base + ["--resume", "--time-budget", str(a.minutes * 60)], log) != 0:
        result["error"] = f"resumed training failed: {log}"
        return result
    end = evaluate(a, os.path.join(run_dir, "checkpoints", "latest.ckpt"), os.path.join(run_dir, "eval_end"), log)
    best = evaluate(a, os.path.join(run_dir, "checkpoints", "best.ckpt"), os.path.join(run_dir, "eval_best"), log)
    with open(os.path.join(run_dir, "progress.csv")) as f:
        rows = list(csv.DictReader(f))
    peak = max(rows, key=lambda r: float(r["full_coverage_rate"])) if rows else None
    result.update(
        early=metric(early, "full_coverage_rate"),
        end=metric(end, "full_coverage_rate"),
        best=metric(best, "full_coverage_rate"),
        crash_end=metric(end, "crash_rate"),
        peak_training=float(peak["full_coverage_rate"]) if peak else None,
        # Falling coverage with a rising return is the paper rewards' lingering income
        # (docs/results.md), with a falling return a failing learner.
        return_at_peak=float(peak["episode_reward_mean"]) if peak else None,
        return_end=float(rows[-1]["episode_reward_mean"]) if rows else None,
        vf_loss=float(rows[-1]["vf_loss"]) if rows else None,
        vf_explained_var=float(rows[-1]["vf_explained_var"]) if rows else None,
        agent_steps=int(float(rows[-1]["timesteps_total"])) if rows else None,
        progress=os.path.join(run_dir, "progress.csv"),
    )
    return result


def fmt(v, digits=2):
    if v is None:
        return "n/a"
    return f"{v:.{digits}f}" if isinstance(v, float) else str(v)


def plot(a, results):
    series = [r for r in results if r.get("progress")]
    if not series:
        return None
    png = os.path.join(a.out, "learning_curves.png")
    script = [
        "set terminal pngcairo size 1100,650 noenhanced",  # variant names keep their underscores
        f"set output '{png}'",
        "set datafile separator ','",
        "set key outside right",
        "set xlabel 'wall time (min)'",
        "set ylabel 'training full-coverage rate (last 100 episodes)'",
        "set yrange [0:1]",
        "set grid",
    ]
    parts = []
    for r in series:
        parts.append(
            f"'{r['progress']}' using (column('time_total_s')/60):(column('full_coverage_rate')) "
            f"with lines title '{r['variant']} s{r['seed']}'"
        )
    script.append("plot " + ", ".join(parts))
    subprocess.run(["gnuplot"], input="\n".join(script), text=True, check=False)
    return png


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--out", required=True, help="directory of the runs, the table and the curves")
    p.add_argument("--swarmrl", default=os.path.join(ROOT, "build/release/bin/swarmrl"))
    p.add_argument("--config", default="configs/paper.pbtxt")
    p.add_argument("--variants", default=",".join(VARIANTS), help="comma-separated, of: " + ", ".join(VARIANTS))
    p.add_argument("--seeds", type=int, default=2)
    p.add_argument("--first-seed", type=int, default=0,
                   help="training seeds first-seed .. first-seed+seeds-1 (1 with --seeds 1: a second seed)")
    p.add_argument("--early", type=float, default=10, help="minutes before the first evaluation")
    p.add_argument("--minutes", type=float, default=30, help="minutes of training in all")
    p.add_argument("--episodes", type=int, default=100)
    p.add_argument("--eval-seed", type=int, default=1000)
    p.add_argument("--jobs", type=int, default=2)
    a = p.parse_args()
    names = [v for v in a.variants.split(",") if v]
    unknown = [v for v in names if v not in VARIANTS]
    if unknown:
        sys.exit(f"rllib_ablation: unknown variant(s) {', '.join(unknown)}; expected some of: {', '.join(VARIANTS)}")
    if not (0 < a.early <= a.minutes):
        sys.exit(f"rllib_ablation: --early {a.early} must be > 0 and <= --minutes {a.minutes}")
    if a.seeds < 1 or a.first_seed < 0:
        sys.exit(f"rllib_ablation: --seeds {a.seeds} must be >= 1 and --first-seed {a.first_seed} >= 0")
    if not os.access(a.swarmrl, os.X_OK):
        sys.exit(f"rllib_ablation: {a.swarmrl} is not an executable swarmrl binary (make build-cli, or --swarmrl PATH)")
    os.makedirs(a.out, exist_ok=True)
    jobs = [(n, s) for n in names for s in range(a.first_seed, a.first_seed + a.seeds)]
    with concurrent.futures.ThreadPoolExecutor(max_workers=a.jobs) as pool:
        results = list(pool.map(lambda j: train_one(a, *j), jobs))
    png = plot(a, results)
    lines = [
        "# RLlib semantics ablation on " + a.config,
        "",
        "Command: `bench/rllib_ablation.py " + " ".join(shlex.quote(x) for x in sys.argv[1:]) + "`",
        f"Evaluation: {a.episodes} missions of seed {a.eval_seed} (never trained on); training seeds {a.first_seed}..{a.first_seed + a.seeds - 1}.",
        "",
        f"| variant | seed | full cov. at {a.early:g} min | full cov. at {a.minutes:g} min | best.ckpt |"
        " peak (training) | return at peak / end | crash at end | vf_loss end | vf explained var end | agent-steps |",
        "|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    for r in results:
        if r["error"]:
            lines.append(f"| {r['variant']} | {r['seed']} | {r['error']} ||||||||| ")
            continue
        lines.append(
            f"| {r['variant']} | {r['seed']} | {fmt(r['early'])} | {fmt(r['end'])} | {fmt(r['best'])} | "
            f"{fmt(r['peak_training'])} | {fmt(r['return_at_peak'], 0)} / {fmt(r['return_end'], 0)} | "
            f"{fmt(r['crash_end'])} | {fmt(r['vf_loss'], 3)} | "
            f"{fmt(r['vf_explained_var'])} | {r['agent_steps']} |"
        )
    lines += ["", "Variants:", ""]
    for n in names:
        what, sets = VARIANTS[n]
        lines.append(f"- `{n}`: {what}" + (f" (`{' '.join('--set ' + s for s in sets)}`)" if sets else ""))
    if png:
        lines += ["", f"![learning curves]({os.path.basename(png)})"]
    with open(os.path.join(a.out, "ablation.md"), "w") as f:
        f.write("\n".join(lines) + "\n")
    print("\n".join(lines))
    return 1 if any(r["error"] for r in results) else 0


if __name__ == "__main__":
    sys.exit(main())
