"""Tests of the swarmrl Python module (NumPy only), run by CTest.

Environment (tests/python/CMakeLists.txt sets it): PYTHONPATH holds the
module's directory, SWARMRL_BINARY the swarmrl program, SWARMRL_SOURCE_DIR the
repository.
"""
import json
import os
import subprocess
import tempfile
import unittest

import numpy as np

import swarmrl

BINARY = os.environ["SWARMRL_BINARY"]
SOURCE = os.environ["SWARMRL_SOURCE_DIR"]
QUICKSTART = os.path.join(SOURCE, "configs", "quickstart.pbtxt")


def swarmrl_cli(*args, check=True):
    return subprocess.run([BINARY, *args], capture_output=True, text=True, check=check)


def read_log(path):
    """Episodes of an episode log: [(episode line, [step lines], end line)]."""
    episodes = []
    with open(path) as f:
        for line in f:
            row = json.loads(line)
            if row["type"] == "episode":
                episodes.append([row, [], None])
            elif row["type"] == "step":
                episodes[-1][1].append(row)
            else:
                episodes[-1][2] = row
    return episodes


def data_pointer(a):
    return a.__array_interface__["data"][0]


class Fixture(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.log = os.path.join(cls.tmp.name, "random.jsonl")
        swarmrl_cli("rollout", "--config", QUICKSTART, "--policy", "random",
                    "--episodes", "3", "--seed", "9", "--log", cls.log)
        cls.episodes = read_log(cls.log)

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()


class VecEnvShapes(Fixture):
    def test_reset_and_step_shapes_and_dtypes(self):
        env = swarmrl.VecEnv(QUICKSTART, num_envs=3, seed=1)
        self.assertEqual((env.num_envs, env.num_uavs, env.num_agents), (3, 2, 6))
        self.assertEqual(env.obs_size, 135)
        self.assertEqual(env.num_actions, 4)
        self.assertEqual(env.single_observation_space.shape, (135,))
        self.assertEqual(env.single_action_space.n, 4)
        obs, info = env.reset()
        self.assertEqual((obs.shape, obs.dtype), ((6, 135), np.float32))
        self.assertEqual((info["action_mask"].shape, info["action_mask"].dtype), ((6, 4), np.bool_))
        obs, rew, term, trunc, info = env.step(np.zeros(6, np.int32))
        self.assertEqual((obs.shape, obs.dtype), ((6, 135), np.float32))
        self.assertEqual((rew.shape, rew.dtype), ((6,), np.float32))
        self.assertEqual((term.shape, term.dtype, trunc.dtype), ((6,), np.bool_, np.bool_))
        self.assertFalse(obs.flags.writeable)

    def test_shield_masks_moves_and_no_mask_allows_all(self):
        shield = swarmrl.VecEnv(QUICKSTART, num_envs=4, seed=2)
        _, info = shield.reset()
        # SHIELD forbids leaving the grid: a UAV starts on a border, so some move is masked.
        self.assertFalse(info["action_mask"].all())
        self.assertTrue(info["action_mask"].any(axis=1).all())
        plain = swarmrl.VecEnv(None, num_envs=4, seed=2)  # the paper: NO_MASK
        _, info = plain.reset()
        self.assertTrue(info["action_mask"].all())

    def test_step_allocates_no_array_and_writes_in_place(self):
        env = swarmrl.VecEnv(QUICKSTART, num_envs=4, seed=3)
        obs0, info0 = env.reset()
        rng = np.random.default_rng(0)
        actions = np.zeros(env.num_agents, np.int32)
        first = None
        for _ in range(30):
            actions[:] = rng.integers(0, 4, env.num_agents)
            result = env.step(actions)
            arrays = result[:4] + (result[4]["action_mask"],)
            if first is None:
                first = arrays
                pointers = [data_pointer(a) for a in arrays]
            for a, b in zip(arrays, first):
                self.assertIs(a, b)
            self.assertEqual([data_pointer(a) for a in arrays], pointers)
        self.assertIs(first[0], obs0)
        # The views follow the batch: the data changed under the same object.
        self.assertFalse(np.array_equal(np.array(obs0), env.reset(seed=99)[0]))

        # out= buffers: the caller's arrays come back, filled, call after call.
        n = env.num_agents
        out = (np.empty((n, env.obs_size), np.float32), np.empty(n, np.float32),
               np.empty(n, bool), np.empty(n, bool), np.empty((n, 4), bool))
        pointers = [data_pointer(a) for a in out]
        for _ in range(30):
            actions[:] = rng.integers(0, 4, n)
            obs, rew, term, trunc, info = env.step(actions, out=out)
            for a, b in zip((obs, rew, term, trunc, info["action_mask"]), out):
                self.assertIs(a, b)
            self.assertEqual([data_pointer(a) for a in out], pointers)
            np.testing.assert_array_equal(out[0], env.observations)
            np.testing.assert_array_equal(out[4], env.action_mask)
        # A view of the old batch stays valid (not freed) after reset(seed=...).
        old = env.observations
        env.reset(seed=5)
        self.assertNotEqual(data_pointer(old), data_pointer(env.observations))
        self.assertEqual(float(old.sum()), float(np.array(old).sum()))

    def test_no_array_data_is_allocated_per_step(self):
        """NumPy traces its array data in tracemalloc domain 389047: steps with
        out= buffers allocate none of it, steps that copy obs do."""
        import tracemalloc
        env = swarmrl.VecEnv(QUICKSTART, num_envs=16, seed=6)
        n = env.num_agents
        out = (np.empty((n, env.obs_size), np.float32), np.empty(n, np.float32),
               np.empty(n, bool), np.empty(n, bool), np.empty((n, 4), bool))
        env.reset(out=out[0])
        actions = np.zeros((64, n), np.int32)
        actions[:] = np.random.default_rng(1).integers(0, 4, actions.shape)

        def numpy_bytes_allocated(copy):
            tracemalloc.start()
            try:
                before = tracemalloc.take_snapshot()
                kept = []
                for a in actions:
                    obs = env.step(a, out=out)[0]
                    if copy:
                        kept.append(np.array(obs))
                after = tracemalloc.take_snapshot()
            finally:
                tracemalloc.stop()
            domain = [tracemalloc.DomainFilter(True, 389047)]
            diff = after.filter_traces(domain).compare_to(before.filter_traces(domain), "filename")
            return sum(d.size_diff for d in diff)

        self.assertEqual(numpy_bytes_allocated(copy=False), 0)
        self.assertGreaterEqual(numpy_bytes_allocated(copy=True), 64 * out[0].nbytes)

    def test_bad_out_buffer(self):
        env = swarmrl.VecEnv(QUICKSTART, num_envs=1)
        env.reset()
        out = (np.empty((2, 135), np.float64), np.empty(2, np.float32), np.empty(2, bool),
               np.empty(2, bool), np.empty((2, 4), bool))
        with self.assertRaisesRegex(ValueError, r"out\[0\] \(obs\)"):
            env.step(np.zeros(2, np.int32), out=out)


class Exactness(Fixture):
    def check_mission(self, mission, episode):
        self.assertEqual(mission["seed"], episode["seed"])
        self.assertEqual(mission["obstacles"], episode["obstacles"])
        self.assertEqual(mission["starts"], episode["starts"])
        self.assertEqual(mission["conditions"], episode["conditions"])
        self.assertEqual(list(mission["wind"]), episode["wind"])

    def test_parallel_env_replays_the_rollout_log(self):
        self.assertEqual(len(self.episodes), 3)
        env = swarmrl.ParallelEnv(QUICKSTART, seed=1234)
        for episode, steps, end in self.episodes:
            env.reset(seed=episode["seed"])
            self.check_mission(env.mission(), episode)
            for line in steps:
                actions = {f"uav_{i}": a for i, a in enumerate(line["actions"]) if a >= 0}
                self.assertEqual(sorted(actions), sorted(env.agents))
                obs, rew, term, trunc, info = env.step(actions)
                state = env.state()
                self.assertEqual(state["positions"], line["positions"])
                self.assertEqual([bool(a) for a in state["active"]], line["active"])
                for i, r in enumerate(line["rewards"]):
                    name = f"uav_{i}"
                    if name in actions:
                        self.assertEqual(rew[name], np.float32(r), (line["t"], name))
                        self.assertEqual(info[name]["crashed"], line["crashed"][i])
                        ended = line["crashed"][i] or line["terminated"]
                        self.assertEqual(term[name], ended)
                    else:
                        self.assertNotIn(name, rew)
            self.assertEqual(env.agents, [])
            state = env.state()
            self.assertEqual((state["reason"], state["t"]), (end["reason"], end["steps"]))
            self.assertEqual(state["return"], end["return"])
            self.assertEqual(state["coverage"], end["coverage"])
            with self.assertRaisesRegex(ValueError, "call reset"):
                env.step({})

    def test_parallel_env_episodes_are_rollouts_episodes(self):
        env = swarmrl.ParallelEnv(QUICKSTART, seed=9)
        for episode, _, _ in self.episodes:
            env.reset()
            self.check_mission(env.mission(), episode)

    def test_vec_env_env_0_replays_the_rollout_log(self):
        env = swarmrl.VecEnv(QUICKSTART, num_envs=2, seed=9)
        env.reset()
        n = env.num_uavs
        actions = np.zeros(env.num_agents, np.int32)
        for e, (episode, steps, end) in enumerate(self.episodes):
            self.assertEqual(env.current_seed(0), episode["seed"])
            self.assertEqual(env.episode_seed(0, e), episode["seed"])
            for line in steps:
                actions[:n] = [max(a, 0) for a in line["actions"]]
                actions[n:] = np.argmax(env.action_mask[n:], axis=1)  # env 1: any legal move
                obs, rew, term, trunc, info = env.step(actions)
                for i, r in enumerate(line["rewards"]):
                    if line["actions"][i] >= 0:
                        self.assertEqual(rew[i], np.float32(r))
                        self.assertEqual(term[i], line["crashed"][i] or line["terminated"])
                        self.assertEqual(trunc[i], line["truncated"] and not line["crashed"][i])
                    self.assertEqual(bool(info["acted"][i]), line["actions"][i] >= 0)
                # Rows of inactive agents (stale observations) allow every move.
                self.assertTrue(info["action_mask"][~env.active].all())
                mine = [s for s in info.get("episodes", []) if s["env"] == 0]
                if line is steps[-1]:
                    self.assertEqual(len(mine), 1)
                    summary = mine[0]
                    self.assertEqual(summary["seed"], episode["seed"])
                    self.assertEqual(summary["return"], end["return"])
                    self.assertEqual(summary["length"], end["steps"])
                    self.assertEqual(summary["coverage"], end["coverage"])
                    self.assertEqual(summary["reason"], end["reason"])
                    # Auto-reset: env 0 is on its next episode, all UAVs active.
                    self.assertEqual(env.episode_index(0), e + 1)
                    self.assertTrue(env.active[:n].all())
                    if trunc[:n].any() or term[:n].any():
                        rows = np.flatnonzero(term[:n] | trunc[:n])
                        self.assertFalse(np.array_equal(info["final_obs"][rows], obs[rows]))
                else:
                    self.assertEqual(mine, [])


    def test_vec_env_reset_env_replays_any_logged_episode(self):
        # Another batch seed: only reset_env(2, S) brings the logged mission.
        env = swarmrl.VecEnv(QUICKSTART, num_envs=3, seed=77)
        env.reset()
        n = env.num_uavs
        episode, steps, end = self.episodes[2]
        self.assertNotEqual(env.current_seed(2), episode["seed"])
        env.reset_env(2, episode["seed"])
        self.assertEqual(env.current_seed(2), episode["seed"])
        self.assertTrue(env.active[2 * n:].all())
        actions = np.zeros(env.num_agents, np.int32)
        for line in steps:
            actions[:2 * n] = np.argmax(env.action_mask[:2 * n], axis=1)  # envs 0, 1: any legal move
            actions[2 * n:] = [max(a, 0) for a in line["actions"]]
            _, rew, _, _, info = env.step(actions)
            for i, r in enumerate(line["rewards"]):
                if line["actions"][i] >= 0:
                    self.assertEqual(rew[2 * n + i], np.float32(r))
        mine = [s for s in info.get("episodes", []) if s["env"] == 2]
        self.assertEqual(len(mine), 1)
        self.assertEqual(mine[0]["seed"], episode["seed"])
        self.assertEqual(mine[0]["return"], end["return"])
        self.assertEqual(mine[0]["reason"], end["reason"])
        with self.assertRaises(IndexError):
            env.reset_env(3, 1)


class BadInput(unittest.TestCase):
    def cli_error(self, *args):
        result = swarmrl_cli("rollout", "--episodes", "1", "--log", os.devnull, *args, check=False)
        self.assertEqual(result.returncode, 1, result.stderr)
        return result.stderr

    def test_bad_config_path(self):
        cli = swarmrl_cli("rollout", "--config", "no/such.pbtxt", check=False).stderr
        for face in (swarmrl.VecEnv, swarmrl.ParallelEnv, swarmrl.resolve_config):
            with self.assertRaises(ValueError) as caught:
                face("no/such.pbtxt")
            self.assertEqual(str(caught.exception), "config: File does not exist: no/such.pbtxt")
            self.assertIn("--" + str(caught.exception), cli)
        with tempfile.TemporaryDirectory() as tmp:
            bad = os.path.join(tmp, "bad.pbtxt")
            with open(bad, "w") as f:
                f.write("env { num_uavs: two }\n")
            with self.assertRaises(ValueError) as caught:
                swarmrl.VecEnv(bad)
            self.assertIn("bad.pbtxt", str(caught.exception))
            self.assertIn(str(caught.exception), self.cli_error("--config", bad))

    def test_bad_overrides_get_the_command_lines_messages(self):
        for override, named in (("env.num_uavz=3", "num_uavz"), ("env.num_uavs=99", "env.num_uavs"),
                                ("nonsense", "expected field=value"),
                                ("ppo.gamma=abc", "ppo.gamma")):
            for face in (swarmrl.VecEnv, swarmrl.ParallelEnv):
                with self.assertRaises(ValueError) as caught:
                    face(QUICKSTART, overrides=[override])
                message = str(caught.exception)
                self.assertIn(named, message)
                self.assertIn(message, self.cli_error("--config", QUICKSTART, "--set", override))

    def test_bad_actions_leave_the_batch_unstepped(self):
        env = swarmrl.VecEnv(QUICKSTART, num_envs=2, seed=4)
        env.reset()
        before = np.array(env.observations)
        with self.assertRaisesRegex(ValueError, r"actions: shape \(3,\); expected \(4,\)"):
            env.step(np.zeros(3, np.int32))
        with self.assertRaisesRegex(ValueError, r"actions: shape \(2, 2\)"):
            env.step(np.zeros((2, 2), np.int32))
        with self.assertRaisesRegex(ValueError, "dtype float64"):
            env.step(np.zeros(4))
        with self.assertRaisesRegex(ValueError, r"actions\[3\] = 7 \(env 1, uav 1\)"):
            env.step(np.array([0, 0, 0, 7], np.int32))
        with self.assertRaisesRegex(ValueError, r"actions\[0\] = -1"):
            env.step(np.array([-1, 0, 0, 0], np.int64))
        np.testing.assert_array_equal(env.observations, before)
        env.step(np.array([0, 1, 2, 3], np.int64))  # another integer dtype is converted
        self.assertFalse(np.array_equal(env.observations, before))

    def test_bad_parallel_actions(self):
        env = swarmrl.ParallelEnv(QUICKSTART, seed=4)
        env.reset()
        with self.assertRaisesRegex(ValueError, "action of 'uav_1': 4; expected 0 to 3"):
            env.step({"uav_0": 0, "uav_1": 4})
        with self.assertRaisesRegex(ValueError, "action of 'uav_0': 1.0"):
            env.step({"uav_0": 1.0, "uav_1": 0})
        with self.assertRaisesRegex(ValueError, "no action for 'uav_1'"):
            env.step({"uav_0": 0})
        with self.assertRaisesRegex(ValueError, "'uav_7' is not an agent"):
            env.step({"uav_0": 0, "uav_1": 0, "uav_7": 0})
        with self.assertRaisesRegex(ValueError, "uav_3"):
            env.action_space("uav_3")
        self.assertEqual(env.action_space("uav_1").n, 4)
        self.assertEqual(env.state()["t"], 0)  # nothing was stepped
        env.step({"uav_0": np.int64(0), "uav_1": 0})
        self.assertEqual(env.state()["t"], 1)


class Checkpoints(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.overrides = ["model.hidden_sizes=16,16", "ppo.train_batch_size=1000",
                         "ppo.minibatch_size=250", "ppo.num_epochs=2", "actor.num_envs=4",
                         "actor.num_actors=1", "trainer.eval_episodes=0"]
        args = ["train", "--config", QUICKSTART, "--local", "--iterations", "2",
                "--runs-dir", cls.tmp.name, "--run", "tiny"]
        for o in cls.overrides:
            args += ["--set", o]
        swarmrl_cli(*args)
        cls.run_dir = os.path.join(cls.tmp.name, "tiny")
        cls.ckpt = os.path.join(cls.run_dir, "checkpoints", "latest.ckpt")

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def test_greedy_actions_are_what_swarmrl_picks(self):
        policy = swarmrl.Policy(self.ckpt)
        self.assertEqual((policy.obs_size, policy.num_actions), (135, 4))
        self.assertEqual(policy.policy_version, 2)
        log = os.path.join(self.tmp.name, "greedy.jsonl")
        config = os.path.join(self.run_dir, "config.pbtxt")
        swarmrl_cli("rollout", "--config", config, "--policy", "checkpoint:" + self.ckpt,
                    "--deterministic", "--episodes", "2", "--seed", "5", "--log", log)
        env = swarmrl.ParallelEnv(config, seed=5)
        compared = 0
        for episode, steps, _ in read_log(log):
            observations, infos = env.reset()
            self.assertEqual(env.mission()["seed"], episode["seed"])
            rows = np.stack([observations[a] for a in env.possible_agents])
            for line in steps:
                actions, logp = policy.act(rows, deterministic=True)
                self.assertEqual((actions.dtype, logp.dtype), (np.int32, np.float32))
                for i, a in enumerate(line["actions"]):
                    if a >= 0:
                        self.assertEqual(actions[i], a, (episode["seed"], line["t"], i))
                        compared += 1
                observations, *_ = env.step({f"uav_{i}": int(actions[i])
                                             for i, a in enumerate(line["actions"]) if a >= 0})
                for name, o in observations.items():
                    rows[env.possible_agents.index(name)] = o
        self.assertGreater(compared, 20)

    def test_act_values_and_masks(self):
        policy = swarmrl.Policy(self.ckpt, seed=3)
        env = swarmrl.VecEnv(os.path.join(self.run_dir, "config.pbtxt"), num_envs=8, seed=1)
        obs, info = env.reset()
        values = policy.values(obs)
        self.assertEqual((values.shape, values.dtype), ((16,), np.float32))
        actions, logp = policy.act(obs)
        self.assertTrue(((actions >= 0) & (actions < 4)).all())
        self.assertTrue((logp <= 0).all())
        # The checkpoint's SHIELD mask: sampled actions are allowed ones.
        self.assertTrue(info["action_mask"][np.arange(16), actions].all())
        # A further mask leaving one of the allowed moves per row: that one is taken.
        allowed = info["action_mask"]
        last = 3 - np.argmax(allowed[:, ::-1], axis=1)
        only = np.zeros((16, 4), bool)
        only[np.arange(16), last] = True
        actions, logp = policy.act(obs, mask=only)
        np.testing.assert_array_equal(actions, last)
        np.testing.assert_allclose(logp, 0, atol=1e-4)
        with self.assertRaisesRegex(ValueError, r"obs: expected shape \(n, 135\)"):
            policy.act(np.zeros((2, 10), np.float32))
        with self.assertRaisesRegex(ValueError, "no/such.ckpt"):
            swarmrl.Policy("no/such.ckpt")

    def test_a_local_checkpoint_on_another_grid_masks_with_that_grid(self):
        # Trained (here: written) for 8 UAVs on 20 x 20, flown on 12 x 12: LOCAL's
        # neighbour offsets are divided by the flown grid's width - 1, so the
        # SHIELD must read them with the flown grid's layout.
        local = self.overrides + ["env.observation=LOCAL", "env.num_uavs=8"]
        trained = local + ["env.width=20", "env.height=20"]
        flown = local + ["env.width=12", "env.height=12"]
        zeros = [(np.zeros((16, 227), np.float32), np.zeros(16, np.float32)),
                 (np.zeros((16, 16), np.float32), np.zeros(16, np.float32))]
        path = os.path.join(self.tmp.name, "local20.ckpt")
        swarmrl.write_checkpoint(path, QUICKSTART, trained,
                                 policy=zeros + [(np.zeros((4, 16), np.float32), np.zeros(4, np.float32))],
                                 value=zeros + [(np.zeros((1, 16), np.float32), np.zeros(1, np.float32))])
        on_flown = swarmrl.Policy(path, config=QUICKSTART, overrides=flown)
        on_trained = swarmrl.Policy(path)
        env = swarmrl.VecEnv(QUICKSTART, num_envs=8, seed=4, overrides=flown)
        obs, info = env.reset()
        rng = np.random.default_rng(5)
        differ = 0
        for _ in range(30):
            masked = on_flown.logits(obs) < -1e3  # zero weights: only the mask sets a logit
            np.testing.assert_array_equal(masked, ~info["action_mask"])
            differ += int(((on_trained.logits(obs) < -1e3) != masked).any(axis=1).sum())
            allowed = info["action_mask"]
            actions = np.array([rng.choice(np.flatnonzero(row)) for row in allowed], np.int64)
            obs, _, _, _, info = env.step(actions)
        self.assertGreater(differ, 0, "the trained grid's layout never misread a neighbour")
        with self.assertRaisesRegex(ValueError, "trained on observations of size 227"):
            swarmrl.Policy(path, config=QUICKSTART, overrides=self.overrides)  # PAPER: 135

    def test_write_checkpoint_round_trip(self):
        rng = np.random.default_rng(7)
        sizes = [135, 16, 16]

        def layers(out_size):
            dims = sizes + [out_size]
            return [(rng.normal(0, 0.3, (dims[i + 1], dims[i])).astype(np.float32),
                     rng.normal(0, 0.1, dims[i + 1]).astype(np.float32))
                    for i in range(len(dims) - 1)]

        def forward(net, x):
            for i, (w, b) in enumerate(net):
                x = x @ w.T + b
                if i < len(net) - 1:
                    x = np.tanh(x)
            return x

        pi, vf = layers(4), layers(1)
        path = os.path.join(self.tmp.name, "peer.ckpt")
        swarmrl.write_checkpoint(path, QUICKSTART, self.overrides, policy=pi, value=vf,
                                 timesteps=123)
        policy = swarmrl.Policy(path)
        self.assertEqual(policy.timesteps_total, 123)
        env = swarmrl.VecEnv(QUICKSTART, num_envs=4, seed=2, overrides=self.overrides)
        obs, info = env.reset()
        want = forward(pi, obs.astype(np.float64))
        want[~info["action_mask"]] = -1e4  # the config's SHIELD mask
        np.testing.assert_allclose(policy.logits(obs), want, rtol=1e-4, atol=1e-4)
        np.testing.assert_allclose(policy.values(obs), forward(vf, obs)[:, 0], rtol=1e-4, atol=1e-4)
        result = swarmrl_cli("eval", "--config", QUICKSTART, *sum((["--set", o] for o in self.overrides), []),
                             "--policy", "checkpoint:" + path, "--episodes", "2",
                             "--out", os.path.join(self.tmp.name, "eval"))
        self.assertTrue(os.path.exists(os.path.join(self.tmp.name, "eval", "report.json")), result.stdout)
        with self.assertRaisesRegex(ValueError, r"policy\[1\] W: expected shape \(16, 16\)"):
            swarmrl.write_checkpoint(path, QUICKSTART, self.overrides,
                                     policy=[pi[0], (pi[0][0], pi[1][1]), pi[2]], value=vf)
        with self.assertRaisesRegex(ValueError, "value: 2 layers"):
            swarmrl.write_checkpoint(path, QUICKSTART, self.overrides, policy=pi, value=vf[:2])


if __name__ == "__main__":
    unittest.main()
