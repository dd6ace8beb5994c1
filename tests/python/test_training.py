"""Training-side pieces: samples from scenes (ground truth in the ego frame, nearest agents kept),
the stage-II row matching, and a training step that lowers the loss."""

import json
import math
import os
import unittest

import numpy as np
import torch

from graphworld.config import GraphWorldConfig
from graphworld.dataset import frame_sample, row_match
from graphworld.model import GraphWorldHead
from graphworld.train import batch_inputs, losses_for, total

ROOT = os.path.join(os.path.dirname(__file__), "..", "..")


def scene(name="highway_cut_in"):
    with open(os.path.join(ROOT, "scenes", "builtin", name + ".gwscene.json")) as f:
        return json.load(f)


class Samples(unittest.TestCase):
    def test_ground_truth_is_in_the_current_ego_frame(self):
        s = scene()
        cfg = GraphWorldConfig()
        k = 10
        x = frame_sample(s, k, cfg, max_agents=32)
        ex, ey, eyaw = s["frames"][k]["ego"]["pose"]
        fx, fy, _ = s["frames"][k]["ego"]["future"][3]
        c, sn = math.cos(eyaw), math.sin(eyaw)
        np.testing.assert_allclose(x["gt_ego"][3], [c * (fx - ex) + sn * (fy - ey),
                                                    -sn * (fx - ex) + c * (fy - ey)], atol=1e-4)
        self.assertTrue(x["gt_ego_valid"].all())

    def test_only_the_nearest_agents_are_kept_nearest_first(self):
        s = scene("urban_stop_and_go")
        x = frame_sample(s, 20, GraphWorldConfig(), max_agents=4)
        self.assertEqual(int(x["agent_valid"].sum()), 4)
        d = np.hypot(x["agent_hist"][:, -1, 0], x["agent_hist"][:, -1, 1])
        self.assertTrue(np.all(np.diff(d) >= 0))
        everyone = frame_sample(s, 20, GraphWorldConfig(), max_agents=200)
        d_all = np.hypot(everyone["agent_hist"][:, -1, 0], everyone["agent_hist"][:, -1, 1])
        n = int(everyone["agent_valid"].sum())
        self.assertAlmostEqual(float(d[3]), float(np.sort(d_all[:n])[3]), places=5)

    def test_frames_without_a_future_are_not_samples(self):
        s = scene()
        s["frames"][5]["ego"]["future"] = []
        self.assertIsNone(frame_sample(s, 5, GraphWorldConfig(), max_agents=8))


class StageTwo(unittest.TestCase):
    def test_rows_match_by_track_id_and_the_ego_to_the_ego(self):
        m = row_match(np.array([[5, 7, -1]]), np.array([[7, 9, 5]]))
        np.testing.assert_array_equal(m, [[2, 0, -1, 3]])


class TrainingStep(unittest.TestCase):
    def test_a_few_steps_lower_the_loss(self):
        torch.manual_seed(0)
        cfg = GraphWorldConfig(C=16, heads=2, M=2, M_ego=2, velocity_prior=True)
        s = scene()
        stacked = {}
        for k in range(8, 16):
            x = frame_sample(s, k, cfg, max_agents=6)
            for name, v in x.items():
                stacked.setdefault(name, []).append(v)
        data = {n: np.stack(v) for n, v in stacked.items()}
        model = GraphWorldHead(cfg)
        opt = torch.optim.Adam(model.parameters(), lr=3e-3)
        gen = torch.Generator().manual_seed(1)
        losses = []
        for _ in range(30):
            x = batch_inputs(data, np.arange(8))
            loss = total(losses_for(model, model(x), x, gen), 0.1)
            opt.zero_grad()
            loss.backward()
            opt.step()
            losses.append(float(loss))
        self.assertLess(losses[-1], 0.6 * losses[0])


if __name__ == "__main__":
    unittest.main()
