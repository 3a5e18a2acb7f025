#!/usr/bin/env python3
"""Agent-steps per CPU second of swarmrl.VecEnv with uniformly random actions,
the Python side of `swarmrl bench env` (same config, envs and counting: the
agents that acted, per CPU second of this thread). Random actions come from
a table drawn beforehand, as the C++ bench draws them outside the env.
Last line: vecenv_agent_steps_per_s: N."""
import argparse
import time

import numpy as np

import swarmrl

p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
p.add_argument("--config", default=None)
p.add_argument("--set", action="append", default=[], dest="overrides")
p.add_argument("--envs", type=int, default=64)
p.add_argument("--seconds", type=float, default=3)
args = p.parse_args()

env = swarmrl.VecEnv(args.config, num_envs=args.envs, seed=1, overrides=args.overrides)
env.reset()
table = np.random.default_rng(2).integers(0, 4, (256, env.num_agents)).astype(np.int32)
for i in range(100):  # warm-up, as the C++ bench
    env.step(table[i % 256])
start_steps, steps = env.agent_steps, 0
cpu0, wall0 = time.thread_time(), time.perf_counter()
while time.perf_counter() - wall0 < args.seconds:
    for i in range(200):
        env.step(table[i % 256])
    steps += 200
cpu = time.thread_time() - cpu0
agent_steps = env.agent_steps - start_steps
print(f"envs: {args.envs}\nbatch_steps: {steps}\nagent_steps: {agent_steps}")
print(f"wall_agent_steps_per_s: {agent_steps / (time.perf_counter() - wall0):.0f}")
print(f"vecenv_agent_steps_per_s: {agent_steps / cpu:.0f}")
