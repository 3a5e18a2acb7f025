#!/usr/bin/env python3
"""PPO in PyTorch on swarmrl.VecEnv: the peer swarmrl's own trainer is
measured against (bench/peer_bench.sh, `make bench-peer`).

Written the way CleanRL's single-file ppo.py is (and its ppo_mask variant for
invalid-action masking): every hyperparameter named once, at the top, from
the same resolved swarmrl config; the loss readable top to bottom. It mirrors
swarmrl's PPO (docs/ppo.md, learner/ppo_loss.h, learner/trainer.cpp):

  - parameter sharing over UAVs; separate policy and value MLPs
    (model.hidden_sizes, tanh), RLlib's normc init (hidden 1.0, logits
    ppo.logits_init_std, value ppo.value_init_std);
  - masked logits set to -1e4 (learner::ActionMask::kMaskedLogit);
  - GAE(gamma, lambda) per agent; a crash or a failure ends a trajectory
    terminally, MAX_STEPS bootstraps with V(final observation), the batch's
    end bootstraps with V(current observation);
  - advantages standardised over the whole batch (std floored at 1e-4);
  - loss = -L_clip + vf_loss_coeff * mean(min((V - R)^2, vf_clip_param))
           + kl_coeff * KL(old || new) - entropy_coeff * H
    (RLlib's SQUARED_ERROR value clip, no factor 0.5), Adam with PyTorch's
    defaults, num_epochs passes of n // minibatch_size shuffled minibatches;
  - RLlib's adaptive KL coefficient from the iteration's mean KL;
  - lr from ppo.lr_schedule at the agent-steps trained before the iteration.

Differences: one process, one VecEnv of actor.num_envs * actor.num_actors
envs; the batch is cut at train_batch_size agent-steps or just above
(swarmrl: whole fragments of actor.fragment_length steps, each bootstrapped
at its end). ppo.vf_clip VALUE_CHANGE, count_steps_by ENV_STEPS,
max_steps_end TERMINAL, grad_clip and the observation filter are refused,
not mirrored.

Writes the trained nets as a swarmrl checkpoint (swarmrl.write_checkpoint),
so `swarmrl eval --policy checkpoint:PATH` evaluates it, and a JSON line of
statistics.
"""
import argparse
import json
import time

import numpy as np
import torch
import torch.nn as nn

import swarmrl


def parse_args():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--config", default=None, help="swarmrl config (configs/*.pbtxt)")
    p.add_argument("--set", action="append", default=[], dest="overrides",
                   help="config override field=value, as swarmrl's --set (repeatable)")
    p.add_argument("--seconds", type=float, default=600, help="training wall time")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--threads", type=int, default=2, help="torch.set_num_threads")
    p.add_argument("--checkpoint", required=True, help="where to write the swarmrl checkpoint")
    p.add_argument("--stats", default=None, help="write the statistics as JSON here")
    return p.parse_args()


def lr_at(schedule, lr, timesteps):
    """ppo.lr_schedule [t0, lr0, t1, lr1, ...]: linear between points, the last lr after."""
    if not schedule:
        return lr
    points = list(zip(schedule[0::2], schedule[1::2]))
    for (t0, lr0), (t1, lr1) in zip(points, points[1:]):
        if timesteps < t1:
            return lr0 + (timesteps - t0) / (t1 - t0) * (lr1 - lr0)
    return points[-1][1]


def normc_linear(n_in, n_out, std):
    """RLlib's normc_initializer: each output unit's weight row has norm std; bias 0."""
    layer = nn.Linear(n_in, n_out)
    with torch.no_grad():
        w = torch.randn(n_out, n_in)
        layer.weight.copy_(w * std / w.norm(dim=1, keepdim=True))
        layer.bias.zero_()
    return layer


def mlp(sizes, out_std):
    layers = []
    for i in range(len(sizes) - 2):
        layers += [normc_linear(sizes[i], sizes[i + 1], 1.0), nn.Tanh()]
    layers.append(normc_linear(sizes[-2], sizes[-1], out_std))
    return nn.Sequential(*layers)


def linear_layers(net):
    return [(m.weight.detach().numpy().astype(np.float32), m.bias.detach().numpy().astype(np.float32))
            for m in net if isinstance(m, nn.Linear)]


MASKED_LOGIT = -1e4  # learner::ActionMask::kMaskedLogit


class Agent(nn.Module):
    def __init__(self, obs_size, hidden, num_actions, logits_std, value_std):
        super().__init__()
        self.actor = mlp([obs_size, *hidden, num_actions], logits_std)
        self.critic = mlp([obs_size, *hidden, 1], value_std)

    def value(self, obs):
        return self.critic(obs).squeeze(-1)

    def masked_logits(self, obs, mask):
        return torch.where(mask, self.actor(obs), torch.tensor(MASKED_LOGIT))


def main():
    args = parse_args()
    cfg = swarmrl.resolve_config(args.config, args.overrides)
    ppo, model, actor = cfg["ppo"], cfg["model"], cfg["actor"]
    for field, want in (("vf_clip", "SQUARED_ERROR"), ("count_steps_by", "AGENT_STEPS"),
                        ("max_steps_end", "BOOTSTRAP")):
        if ppo[field] != want:
            raise SystemExit(f"peer_ppo: ppo.{field}={ppo[field]} is not mirrored (only {want})")
    if ppo["grad_clip"] > 0 or model["observation_filter"] != "NO_FILTER":
        raise SystemExit("peer_ppo: ppo.grad_clip and model.observation_filter are not mirrored")

    # Hyperparameters, each named once (the resolved swarmrl config's values).
    lr, lr_schedule = ppo["lr"], ppo["lr_schedule"]
    gamma, gae_lambda = ppo["gamma"], ppo["lambda"]
    clip_coef, vf_clip = ppo["clip_param"], ppo["vf_clip_param"]
    vf_coef, ent_coef = ppo["vf_loss_coeff"], ppo["entropy_coeff"]
    kl_coeff, kl_target = ppo["kl_coeff"], ppo["kl_target"]
    batch_size, minibatch_size = ppo["train_batch_size"], ppo["minibatch_size"]
    update_epochs, norm_adv = ppo["num_epochs"], ppo["standardize_advantages"]
    reward_scale = ppo["reward_scale"]
    num_envs = actor["num_envs"] * actor["num_actors"]

    torch.set_num_threads(args.threads)
    torch.manual_seed(args.seed)
    envs = swarmrl.VecEnv(args.config, num_envs=num_envs, seed=args.seed, overrides=args.overrides)
    N, obs_size = envs.num_agents, envs.obs_size
    agent = Agent(obs_size, model["hidden_sizes"], envs.num_actions,
                  ppo["logits_init_std"], ppo["value_init_std"])
    optimizer = torch.optim.Adam(agent.parameters(), lr=lr_at(lr_schedule, lr, 0), eps=1e-8)

    # Rollout storage: T env steps of N agents; T covers a batch with every agent active.
    T = 2 * (batch_size + N - 1) // N + 1
    obs_buf = np.zeros((T, N, obs_size), np.float32)
    mask_buf = np.zeros((T, N, 4), bool)
    actions_buf = np.zeros((T, N), np.int32)
    logp_buf = np.zeros((T, N), np.float32)
    logits_buf = np.zeros((T, N, 4), np.float32)
    values_buf = np.zeros((T, N), np.float32)
    rewards_buf = np.zeros((T, N), np.float32)
    term_buf = np.zeros((T, N), bool)
    trunc_buf = np.zeros((T, N), bool)
    valid_buf = np.zeros((T, N), bool)
    final_values = np.zeros((T, N), np.float32)

    next_obs, info = envs.reset(seed=args.seed)
    next_mask = info["action_mask"]
    active = envs.active
    timesteps, iteration, episodes = 0, 0, []
    sample_s = update_s = 0.0
    start = time.time()
    while time.time() - start < args.seconds:
        # 1. Rollout: at least batch_size agent-steps (transitions of active agents).
        t0 = time.time()
        steps, collected = 0, 0
        while collected < batch_size:
            obs_buf[steps] = next_obs
            mask_buf[steps] = next_mask
            valid_buf[steps] = active
            with torch.no_grad():
                obs_t = torch.from_numpy(obs_buf[steps])
                logits = agent.masked_logits(obs_t, torch.from_numpy(mask_buf[steps]))
                dist = torch.distributions.Categorical(logits=logits)
                action = dist.sample()
                logp_buf[steps] = dist.log_prob(action).numpy()
                logits_buf[steps] = logits.numpy()
                values_buf[steps] = agent.value(obs_t).numpy()
            actions_buf[steps] = action.numpy()
            next_obs, reward, term, trunc, info = envs.step(actions_buf[steps])
            rewards_buf[steps] = reward * reward_scale
            term_buf[steps], trunc_buf[steps] = term, trunc
            if trunc.any():  # MAX_STEPS bootstraps with the value of the final observation
                with torch.no_grad():
                    final_values[steps, trunc] = agent.value(torch.from_numpy(info["final_obs"][trunc])).numpy()
            next_mask, active = info["action_mask"], envs.active
            episodes += info.get("episodes", [])
            collected += int(valid_buf[steps].sum())
            steps += 1
        sample_s += time.time() - t0

        # 2. GAE per agent, backwards; invalid rows (inactive agents) carry nothing.
        t1 = time.time()
        with torch.no_grad():
            next_value = agent.value(torch.from_numpy(np.array(next_obs))).numpy()  # a copy: obs is read-only
        advantages = np.zeros((steps, N), np.float32)
        lastgaelam = np.zeros(N, np.float32)
        for t in reversed(range(steps)):
            ended = term_buf[t] | trunc_buf[t]
            bootstrap = np.where(term_buf[t], 0.0, np.where(trunc_buf[t], final_values[t], next_value))
            delta = rewards_buf[t] + gamma * bootstrap - values_buf[t]
            adv = delta + gamma * gae_lambda * (~ended) * lastgaelam
            valid = valid_buf[t]
            advantages[t] = np.where(valid, adv, 0.0)
            lastgaelam = np.where(valid, adv, lastgaelam)
            next_value = np.where(valid, values_buf[t], next_value)
        valid = valid_buf[:steps].reshape(-1)
        b_obs = torch.from_numpy(obs_buf[:steps].reshape(-1, obs_size)[valid])
        b_mask = torch.from_numpy(mask_buf[:steps].reshape(-1, 4)[valid])
        b_actions = torch.from_numpy(actions_buf[:steps].reshape(-1)[valid]).long()
        b_logp = torch.from_numpy(logp_buf[:steps].reshape(-1)[valid])
        b_old_logits = torch.from_numpy(logits_buf[:steps].reshape(-1, 4)[valid])
        b_adv = torch.from_numpy(advantages.reshape(-1)[valid])
        b_returns = b_adv + torch.from_numpy(values_buf[:steps].reshape(-1)[valid])
        if norm_adv:
            b_adv = (b_adv - b_adv.mean()) / b_adv.std(unbiased=False).clamp_min(1e-4)
        n = b_obs.shape[0]
        timesteps_before = timesteps
        timesteps += n

        # 3. PPO update.
        for group in optimizer.param_groups:
            group["lr"] = lr_at(lr_schedule, lr, timesteps_before)
        old_logp_all = torch.log_softmax(b_old_logits, dim=1)
        m = min(minibatch_size, n)
        kls = []
        for epoch in range(update_epochs):
            order = torch.randperm(n)
            for b in range(max(1, n // m)):
                mb = order[b * m:(b + 1) * m]
                logits = agent.masked_logits(b_obs[mb], b_mask[mb])
                logp_all = torch.log_softmax(logits, dim=1)
                newlogprob = logp_all.gather(1, b_actions[mb, None]).squeeze(1)
                ratio = (newlogprob - b_logp[mb]).exp()
                mb_adv = b_adv[mb]

                # Clipped surrogate (L_clip, as a loss to minimise).
                pg_loss = -torch.min(ratio * mb_adv,
                                     torch.clamp(ratio, 1 - clip_coef, 1 + clip_coef) * mb_adv).mean()
                # Value loss: the squared error clipped at vf_clip (no gradient where clipped).
                v_loss = torch.clamp((agent.value(b_obs[mb]) - b_returns[mb]) ** 2, max=vf_clip).mean()
                # KL(old || new) and entropy of the masked distributions.
                p_old = old_logp_all[mb].exp()
                kl = (p_old * (old_logp_all[mb] - logp_all)).sum(1).mean()
                entropy = -(logp_all.exp() * logp_all).sum(1).mean()
                loss = pg_loss + vf_coef * v_loss + kl_coeff * kl - ent_coef * entropy

                optimizer.zero_grad()
                loss.backward()
                optimizer.step()
                kls.append(kl.item())
        # RLlib's adaptive KL coefficient, from the iteration's mean KL.
        mean_kl = float(np.mean(kls))
        if kl_coeff > 0:
            if mean_kl > 2 * kl_target:
                kl_coeff *= 1.5
            elif mean_kl < 0.5 * kl_target:
                kl_coeff *= 0.5
        update_s += time.time() - t1
        iteration += 1
        recent = episodes[-100:]
        full = np.mean([e["reason"] == "COMPLETE" for e in recent]) if recent else float("nan")
        print(f"iter {iteration} timesteps {timesteps} full_coverage {full:.2f} kl {mean_kl:.4f} "
              f"kl_coeff {kl_coeff:.3g} lr {optimizer.param_groups[0]['lr']:.3g}", flush=True)

    wall = time.time() - start
    swarmrl.write_checkpoint(args.checkpoint, args.config, args.overrides,
                             policy=linear_layers(agent.actor), value=linear_layers(agent.critic),
                             timesteps=timesteps, iteration=iteration)
    stats = {"agent_steps": timesteps, "wall_s": wall, "sample_s": sample_s, "update_s": update_s,
             "iterations": iteration, "episodes": len(episodes)}
    print(json.dumps(stats), flush=True)
    if args.stats:
        with open(args.stats, "w") as f:
            json.dump(stats, f)


if __name__ == "__main__":
    main()
