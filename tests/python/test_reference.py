"""Unit tests of the PyTorch reference: losses on hand-made cases, batching, flow-time probe."""

import dataclasses
import json
import os
import unittest

import torch

from graphworld import GraphWorldConfig, GraphWorldHead
from graphworld.features import frame_inputs
from graphworld.losses import (flow_matching_loss, planning_loss, winner_takes_all,
                               world_consistency_loss)

ROOT = os.path.join(os.path.dirname(__file__), "..", "..")


def small_model():
    torch.manual_seed(0)
    return GraphWorldHead(GraphWorldConfig(C=16, heads=2, M=3, M_ego=3, T=4, L=3, K=3, map_points=5))


def scene_inputs(model, frame=20):
    with open(os.path.join(ROOT, "scenes", "builtin", "urban_stop_and_go.gwscene.json")) as f:
        scene = json.load(f)
    return {k: torch.from_numpy(v) for k, v in frame_inputs(scene, frame, model.cfg).items()}


class WinnerTakesAll(unittest.TestCase):
    def test_exact_mode_has_zero_regression_and_is_chosen(self):
        gt = torch.tensor([[1.0, 0.0], [2.0, 0.0], [3.0, 0.5]])
        traj = torch.stack([gt + 1.0, gt, gt - 2.0])[None]          # [1, K=3, T=3, 2]
        logits = torch.tensor([[0.0, 0.0, 0.0]])
        reg, cls, best = winner_takes_all(traj, logits, gt[None], torch.ones(1, 3, dtype=torch.bool))
        self.assertEqual(int(best), 1)
        self.assertAlmostEqual(float(reg), 0.0, places=6)
        self.assertAlmostEqual(float(cls), float(torch.log(torch.tensor(3.0))), places=5)

    def test_invalid_steps_are_ignored(self):
        gt = torch.tensor([[[1.0, 0.0], [100.0, 100.0]]])
        traj = torch.tensor([[[[1.0, 0.0], [0.0, 0.0]], [[5.0, 0.0], [100.0, 100.0]]]])
        valid = torch.tensor([[True, False]])
        reg, _, best = winner_takes_all(traj, torch.zeros(1, 2), gt, valid)
        self.assertEqual(int(best), 0)
        self.assertAlmostEqual(float(reg), 0.0, places=6)


class TrainingLosses(unittest.TestCase):
    def test_flow_matching_loss_trains_the_velocity_field(self):
        model = small_model()
        x = scene_inputs(model)
        out = model(x)
        loss, relative = flow_matching_loss(model, out, generator=torch.Generator().manual_seed(1))
        self.assertTrue(torch.isfinite(loss))
        self.assertFalse(relative.requires_grad)
        loss.backward()
        self.assertGreater(float(model.wscp.velocity.fc1.weight.grad.abs().sum()), 0.0)
        self.assertGreater(float(model.wscp.phi_tgt.fc1.weight.grad.abs().sum()), 0.0)

    def test_consistency_loss_stops_the_gradient_at_the_next_frame(self):
        w_now = torch.randn(1, 4, 8, requires_grad=True)
        w_next = torch.randn(1, 3, 8, requires_grad=True)
        match = torch.tensor([[2, -1, 0, 1]])
        loss = world_consistency_loss(w_now, w_next, match)
        loss.backward()
        self.assertIsNone(w_next.grad)
        self.assertEqual(float(w_now.grad[0, 1].abs().sum()), 0.0)  # unmatched row
        same = world_consistency_loss(w_next[:, [2, 0, 1]].detach(), w_next, torch.tensor([[2, 0, 1]]))
        self.assertAlmostEqual(float(same), 0.0, places=7)

    def test_planning_loss_is_differentiable(self):
        model = small_model()
        out = model(scene_inputs(model))
        reg, cls = planning_loss(out, torch.zeros(1, 4, 2), torch.ones(1, 4, dtype=torch.bool))
        (reg + cls).backward()
        self.assertGreater(float(model.heads.plan.fc2.weight.grad.abs().sum()), 0.0)


class Reference(unittest.TestCase):
    def test_probe_at_the_ends_reproduces_the_solver_states(self):
        model = small_model().eval()
        x = scene_inputs(model)
        with torch.no_grad():
            out = model(x)
            self.assertTrue(torch.equal(model.probe(out, x, 0.0)["w_t"], out["w_steps"][:, 0]))
            end = model.probe(out, x, 1.0)
            self.assertTrue(torch.allclose(end["w_t"], out["w_steps"][:, -1]))
            self.assertTrue(torch.allclose(end["plan_traj"], out["plan_traj"]))

    def test_unselected_rows_of_the_world_state_stay_zero(self):
        model = small_model().eval()
        with torch.no_grad():
            out = model(scene_inputs(model))
        unselected = ~out["row_mask"][0]
        self.assertGreater(int(unselected.sum()), 0)
        self.assertEqual(float(out["w_steps"][0, :, unselected].abs().sum()), 0.0)


if __name__ == "__main__":
    unittest.main()


class ConfigSchema(unittest.TestCase):
    """The config is declared once (graphworld/model_schema.json for the architecture, the
    settings gwscene/settings_schema.json marks "weights"); C++ reads the same files."""

    def test_fields_and_defaults_are_the_schema_ones(self):
        from graphworld.config import FIELDS, SCHEMA
        from gwscene.settings import SETTINGS
        c = GraphWorldConfig()
        names = [f.name for f in dataclasses.fields(c)]
        self.assertEqual(names, [f["name"] for f in SCHEMA["config"]]
                         + [s["name"] for s in SETTINGS if s.get("weights")])
        for f in FIELDS:
            self.assertEqual(getattr(c, f["name"]), f["default"], f["name"])

    def test_unknown_or_out_of_range_fields_are_refused_by_name(self):
        with self.assertRaisesRegex(ValueError, "unknown fields \\['dropout'\\]"):
            GraphWorldConfig.from_json('{"dropout": 0.1}')
        with self.assertRaisesRegex(ValueError, "step_seconds: expected a value in"):
            GraphWorldConfig(step_seconds=1e-50)
        with self.assertRaisesRegex(ValueError, "solver: expected one of"):
            GraphWorldConfig(solver="rk4")
        self.assertEqual(GraphWorldConfig.from_json(GraphWorldConfig(K=3).to_json()).K, 3)
