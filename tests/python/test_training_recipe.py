"""The plan-selection recipe and the future-content flow target (train.py's defaults): anchors,
the soft classification target, the target world state, the statistics the model card quotes."""

import json
import math
import os
import sys
import unittest

import numpy as np
import torch

from graphworld.anchors import kmeans, plan_anchors
from graphworld.config import GraphWorldConfig
from graphworld.dataset import cached_dataset, frame_sample
from graphworld.features import frame_inputs
from graphworld.future_target import future_histories, future_world_target
from graphworld.losses import importance_loss, interaction_targets, soft_classification
from graphworld.model import GraphWorldHead
from graphworld.train import batch_inputs, losses_for, total
from graphworld.validation import PlanStats, alpha_variance_explained_by_mode

ROOT = os.path.join(os.path.dirname(__file__), "..", "..")


def scene(name):
    with open(os.path.join(ROOT, "scenes", "builtin", name + ".gwscene.json")) as f:
        return json.load(f)


def recipe_config(**kw):
    return GraphWorldConfig(C=16, heads=2, M=3, M_ego=3, velocity_prior=True, plan_anchors=True,
                            plan_attends_motion=True, map_signals=True, **kw)


def samples(cfg, name="urban_stop_and_go", frames=range(8, 16)):
    s = scene(name)
    stacked = {}
    for k in frames:
        for key, v in frame_sample(s, k, cfg, max_agents=8).items():
            stacked.setdefault(key, []).append(v)
    return {key: np.stack(v) for key, v in stacked.items()}


class FutureTarget(unittest.TestCase):
    def test_histories_end_at_the_future_position_with_finite_difference_velocity(self):
        now = torch.tensor([[0.0, 0.0, 1.0, 0.0, 2.0, 0.0, 1.0]])
        future = torch.tensor([[[1.0, 0.0], [2.0, 0.0], [3.0, 1.0], [4.0, 2.0]]])
        ok = torch.ones(1, 4, dtype=torch.bool)
        hist, known = future_histories(now, future, ok, steps=4, L=3, dt=0.5)
        self.assertTrue(bool(known[0]))
        np.testing.assert_allclose(hist[0, -1, :2], [4.0, 2.0])
        np.testing.assert_allclose(hist[0, -1, 4:6], [2.0, 2.0])  # (4, 2) - (3, 1) over 0.5 s
        np.testing.assert_allclose(hist[0, -1, 2:4], [2 ** -0.5, 2 ** -0.5], atol=1e-6)
        np.testing.assert_allclose(hist[0, 0, :2], [2.0, 0.0])  # L = 3 states end at step 4

    def test_an_unknown_future_step_is_not_a_valid_state(self):
        now = torch.zeros(1, 7)
        future = torch.zeros(1, 4, 2)
        ok = torch.tensor([[True, False, True, True]])
        hist, known = future_histories(now, future, ok, steps=4, L=3, dt=0.5)
        self.assertTrue(bool(known[0]))
        self.assertEqual(float(hist[0, 0, 6]), 0.0)  # step 2 needs step 1 for its velocity
        self.assertEqual(float(hist[0, 2, 6]), 1.0)

    def test_the_target_carries_no_gradient_and_moves_the_flow(self):
        torch.manual_seed(0)
        cfg = recipe_config()
        model = GraphWorldHead(cfg)
        x = batch_inputs(samples(cfg), np.arange(4))
        target, known = future_world_target(model, x, steps=4)
        self.assertFalse(target.requires_grad)
        self.assertEqual(tuple(target.shape[:2]), (4, x["agent_valid"].shape[1] + 1))
        self.assertTrue(bool(known[:, -1].all()))  # the ego's future is complete here
        parts = losses_for(model, model(x), x, torch.Generator().manual_seed(1), 1.0, 4)
        self.assertIn("tgt", parts)
        self.assertGreater(float(parts["fm_rel"]), 0.0)
        total(parts, 0.1).backward()
        self.assertGreater(float(model.wscp.velocity.fc1.weight.grad.abs().sum()), 0.0)
        self.assertGreater(float(model.wscp.phi_tgt.fc1.weight.grad.abs().sum()), 0.0)


class PlanSelection(unittest.TestCase):
    def test_soft_target_prefers_the_plan_nearest_the_ground_truth(self):
        gt = torch.tensor([[[1.0, 0.0], [2.0, 0.0]]])
        traj = torch.stack([gt[0], gt[0] + 3.0])[None]  # plan 0 exact, plan 1 3 m off
        valid = torch.ones(1, 2, dtype=torch.bool)
        right = soft_classification(traj, torch.tensor([[5.0, 0.0]]), gt, valid, 1.0)
        wrong = soft_classification(traj, torch.tensor([[0.0, 5.0]]), gt, valid, 1.0)
        self.assertLess(float(right), float(wrong))
        # Against softmax(-ADE): the target puts e^{-sqrt(18)} / (1 + e^{-sqrt(18)}) on plan 1.
        p1 = math.exp(-math.sqrt(18)) / (1 + math.exp(-math.sqrt(18)))
        even = soft_classification(traj, torch.zeros(1, 2), gt, valid, 1.0)
        self.assertAlmostEqual(float(even), math.log(2), places=5)
        best = soft_classification(traj, torch.tensor([[math.log(1 - p1), math.log(p1)]]), gt,
                                   valid, 1.0)
        entropy = -(p1 * math.log(p1) + (1 - p1) * math.log(1 - p1))
        self.assertAlmostEqual(float(best), entropy, places=5)

    def test_kmeans_finds_separated_clusters_nearest_first(self):
        rng = np.random.default_rng(0)
        pts = np.concatenate([rng.normal(0, 0.1, (50, 2)), rng.normal(10, 0.1, (50, 2))])
        centres = kmeans(pts, 2, seed=3)
        np.testing.assert_allclose(centres, [[0, 0], [10, 10]], atol=0.1)

    def test_anchors_are_offsets_from_constant_velocity(self):
        cfg = recipe_config()
        data = samples(cfg, "highway_cut_in", range(0, 24))
        anchors = plan_anchors(data, cfg, seed=7)
        self.assertEqual(anchors.shape, (cfg.M_ego, cfg.T, 2))
        # Mode 0 is the anchor nearest constant velocity.
        norms = np.linalg.norm(anchors.reshape(cfg.M_ego, -1), axis=1)
        self.assertEqual(int(norms.argmin()), 0)

    def test_plans_start_from_their_anchor_and_alpha_reaches_the_plan(self):
        torch.manual_seed(0)
        cfg = recipe_config()
        model = GraphWorldHead(cfg)
        with torch.no_grad():
            model.heads.plan_anchors.copy_(torch.randn(cfg.M_ego, cfg.T, 2) * 5)
        x = batch_inputs(samples(cfg), np.arange(2))
        out = model(x)
        self.assertIn("plan_motion_attn", out)
        N = x["agent_valid"].shape[1]
        self.assertEqual(out["plan_motion_attn"].shape[-1], N * cfg.M + 1)
        out["plan_traj"].sum().backward()
        self.assertGreater(float(model.wscp.f_imp.fc2.weight.grad.abs().sum()), 0.0)


class ImportanceTarget(unittest.TestCase):
    def test_a_mode_is_important_when_it_comes_near_where_the_ego_goes(self):
        gt_ego = torch.tensor([[[1.0, 0.0], [2.0, 0.0], [3.0, 0.0]]])
        valid = torch.tensor([[True, True, False]])
        motion = torch.zeros(1, 2, 2, 3, 2)
        motion[0, 0, 0] = torch.tensor([[10.0, 0], [2.5, 0], [30, 0]])  # 0.5 m off at step 2
        motion[0, 0, 1] = torch.tensor([[10.0, 9], [10, 9], [3, 0]])   # near only where unknown
        motion[0, 1, :] = 50.0
        target = interaction_targets(motion, gt_ego, valid, radius=4.0)
        self.assertEqual(target.tolist(), [[[1.0, 0.0], [0.0, 0.0]]])

    def test_alpha_learns_from_it_on_selected_agents(self):
        torch.manual_seed(0)
        cfg = recipe_config()
        model = GraphWorldHead(cfg)
        x = batch_inputs(samples(cfg), np.arange(3))
        out = model(x)
        loss = importance_loss(out, x["gt_ego"], x["gt_ego_valid"], x["agent_valid"])
        self.assertTrue(torch.isfinite(loss))
        loss.backward()
        self.assertGreater(float(model.wscp.f_imp.fc2.weight.grad.abs().sum()), 0.0)
        self.assertIsNone(model.heads.motion.fc2.weight.grad)  # the target is a constant


class Signals(unittest.TestCase):
    def test_stop_lines_carry_their_light_into_the_inputs(self):
        s = scene("urban_stop_and_go")
        cfg = recipe_config()
        for k in (0, 20, 30):
            x = frame_inputs(s, k, cfg)
            states = {g["map_id"]: g["state"] for g in s["frames"][k]["signals"]}
            ids = [m["id"] for m in s["map"]]
            lines = [i for i in states]
            self.assertTrue(lines)
            # Every kept stop line with a signal has its state, everything else 0.
            index = {"red": 1, "yellow": 2, "green": 3, "unknown": 4}
            kept_signals = sorted(int(v) for v in x["map_signal"][0] if v > 0)
            self.assertTrue(set(kept_signals) <= {index[states[i]] for i in lines})
            self.assertEqual(len(ids), len(set(ids)))

    def test_the_signal_changes_the_map_encoding(self):
        torch.manual_seed(0)
        cfg = recipe_config()
        model = GraphWorldHead(cfg).eval()
        inputs = frame_inputs(scene("urban_stop_and_go"), 0, cfg)
        x = {k: torch.from_numpy(v) for k, v in inputs.items()}
        self.assertGreater(int((x["map_signal"] > 0).sum()), 0)
        with torch.no_grad():
            a = model.encoders(x)["map_pooled"]
            x["map_signal"] = torch.zeros_like(x["map_signal"])
            b = model.encoders(x)["map_pooled"]
        self.assertGreater(float((a - b).abs().max()), 0.0)


class Statistics(unittest.TestCase):
    def test_alpha_variance_explained_by_mode(self):
        mode = np.tile(np.arange(3), 4)
        self.assertAlmostEqual(alpha_variance_explained_by_mode(mode * 0.2 + 0.1, mode), 1.0)
        rng = np.random.default_rng(1)
        noise = rng.normal(0, 1, 3000)
        r2 = alpha_variance_explained_by_mode(noise, np.tile(np.arange(3), 1000))
        self.assertLess(r2, 0.01)
        self.assertTrue(math.isnan(alpha_variance_explained_by_mode(np.ones(6), mode[:6])))

    def test_plan_selection_statistics(self):
        # Two frames, three plans at constant lateral offsets 1, 2 and 0 m from a ground truth at
        # the origin; frame 0 chooses plan 0 (1 m off), frame 1 the best one, plan 2.
        from types import SimpleNamespace
        cfg = SimpleNamespace(T=12, step_seconds=0.5, M_ego=3, M=2, tau=10.0)
        plans = torch.zeros(2, 3, 12, 2)
        plans[:, 0, :, 1], plans[:, 1, :, 1] = 1.0, 2.0
        out = {"plan_traj": plans, "chosen_mode": torch.tensor([0, 2]),
               "plan_prob": torch.full((2, 3), 1 / 3),
               "row_mask": torch.zeros(2, 1, dtype=torch.bool),
               "alpha": torch.zeros(2, 1, 2), "nbr_mask": torch.zeros(2, 1, dtype=torch.bool),
               "nbr_idx": torch.zeros(2, 1, dtype=torch.long), "nbr_dist": torch.zeros(2, 1)}
        x = {"ego_hist": torch.zeros(2, 4, 7), "gt_ego": torch.zeros(2, 12, 2),
             "gt_ego_valid": torch.ones(2, 12, dtype=torch.bool),
             "agent_valid": torch.zeros(2, 1, dtype=torch.bool)}
        stats = PlanStats(cfg)
        stats.add(out, x)
        r = stats.summary()
        self.assertAlmostEqual(r["l2_6s"], 0.5)
        self.assertAlmostEqual(r["best_l2_6s"], 0.0)
        self.assertAlmostEqual(r["picks_best_6s"], 0.5)
        self.assertAlmostEqual(r["fixed_mode_l2_6s"], 0.0)  # plan 2 every time
        # Frame 0's other plans pulled to 15 %: 1 + 0.15 * (0 - 1) = 0.85 m; frame 1 stays at 0.
        self.assertAlmostEqual(r["best_l2_6s_shrunk"], 0.425, places=6)
        self.assertAlmostEqual(r["plan_entropy"], 1.0, places=6)


class FeatureCache(unittest.TestCase):
    def test_a_second_read_comes_from_the_cache_and_equals_the_first(self):
        import tempfile
        cfg = recipe_config()
        paths = [os.path.join(ROOT, "scenes", "builtin", "highway_merge.gwscene.json")]
        with tempfile.TemporaryDirectory() as d:
            a, na = cached_dataset(paths, cfg, 8, d, jobs=1)
            self.assertEqual(len(os.listdir(d)), 1)
            b, nb = cached_dataset(paths, cfg, 8, d, jobs=1)
            np.testing.assert_array_equal(na, nb)
            for k in a:
                np.testing.assert_array_equal(a[k], b[k])


class CommandLineErrors(unittest.TestCase):
    """One line naming the option, a non-zero exit, before any work."""

    def run_module(self, module, *args):
        import subprocess
        env = dict(os.environ, PYTHONPATH=os.path.join(ROOT, "python"))
        return subprocess.run([sys.executable, "-m", module, *args], capture_output=True,
                              text=True, env=env)

    def test_a_flow_target_beyond_the_horizon(self):
        import tempfile
        with tempfile.TemporaryDirectory() as d:
            r = self.run_module("graphworld.train", "--corpus", os.path.join(ROOT, "scenes", "builtin"),
                                "--out", os.path.join(d, "w.safetensors"), "--target-seconds", "7")
            self.assertNotEqual(r.returncode, 0)
            self.assertEqual(r.stderr.strip(),
                             "error: --target-seconds 7.0: beyond the 12-step horizon")
            self.assertEqual(os.listdir(d), [])

    def test_a_table_model_without_a_name(self):
        r = self.run_module("graphworld.model_stats", "--table",
                            os.path.join(ROOT, "scenes", "builtin"), "weights.safetensors")
        self.assertNotEqual(r.returncode, 0)
        self.assertEqual(r.stderr.strip(),
                         "error: --table: expected NAME=WEIGHTS, found 'weights.safetensors'")


if __name__ == "__main__":
    unittest.main()
