"""gwscene.planner_server.serve() against scripted debugger messages (no debugger, no torch)."""

import io
import sys
import unittest

import numpy as np

from gwscene.planner_server import read_message, serve
from gwscene.safetensors_io import encode_safetensors


def request(id, N=3, want=None, **settings):
    meta = {"gw.type": "plan", "gw.id": str(id), "frame": "4", "agent_ids": ",".join(
        str(10 + i) for i in range(N)), "K": "4", "excluded": "11", "ignore_static": "1"}
    if want:
        meta["want"] = want
    meta.update({k: str(v) for k, v in settings.items()})
    classes = np.array([0, 9, 7][:N], np.float32)  # car, traffic_cone, pedestrian
    scores = np.array([0.3, 1.0, 0.9][:N], np.float32)
    return encode_safetensors({"inputs.agent_hist": np.zeros((N, 4, 7), np.float32),
                               "inputs.agent_class": classes, "inputs.agent_score": scores,
                               "inputs.ego_hist": np.zeros((4, 7), np.float32)}, meta)


def run(plan_fn, *messages, **kw):
    out = io.BytesIO()
    stdout = sys.stdout
    try:
        serve(plan_fn, name="t", stdin=io.BytesIO(b"".join(messages)), stdout=out, **kw)
    finally:
        sys.stdout = stdout
    out.seek(0)
    replies = []
    while (m := read_message(out)) is not None:
        replies.append(m)
    return replies


class PlannerServer(unittest.TestCase):
    def test_handshake_declares_settings_outputs_and_sizes(self):
        (tensors, meta), = run(lambda r: {}, encode_safetensors({}, {"gw.type": "hello"}),
                               settings=["K", "tau"], outputs=["alpha"], horizon=6)
        self.assertEqual(meta["gw.type"], "hello")
        self.assertEqual(meta["gw.protocol"], "1")
        self.assertEqual(meta["settings"], "K,tau")
        self.assertEqual(meta["outputs"], "plan_traj,alpha")
        self.assertEqual(meta["horizon"], "6")

    def test_a_request_reads_as_settings_and_arrays_and_the_reply_keeps_its_id(self):
        seen = {}

        def plan(r):
            seen.update(K=r.settings["K"], ids=r.agent_ids, mask=r.excluded_mask().tolist(),
                        cls=r.inputs["agent_class"].dtype)
            print("a log line")  # must not reach the protocol's stdout
            return {"plan_traj": np.ones((2, 12, 2)), "alpha": np.zeros((3, 6))}

        (tensors, meta), = run(plan, request(7), outputs=["alpha"])
        self.assertEqual(meta["gw.type"], "plan")
        self.assertEqual(meta["gw.id"], "7")
        self.assertGreaterEqual(float(meta["compute_ms"]), 0)
        self.assertEqual(tensors["plan_traj"].shape, (2, 12, 2))
        self.assertEqual(seen["K"], 4)
        self.assertEqual(seen["ids"], [10, 11, 12])
        self.assertEqual(seen["mask"], [False, True, False])  # #11 excluded, and a cone at that
        self.assertEqual(seen["cls"], np.int64)

    def test_a_minimum_score_leaves_weak_detections_out(self):
        seen = []
        run(lambda r: seen.append(r.excluded_mask().tolist()) or {"plan_traj": np.ones((2, 12, 2))},
            request(1, min_score="0.5"), request(2, min_score="0.3"), request(3))
        self.assertEqual(seen, [[True, True, False], [False, True, False], [False, True, False]])

    def test_outputs_the_debugger_does_not_want_are_not_sent(self):
        def plan(r):
            return {"plan_traj": np.ones((2, 12, 2)), "alpha": np.zeros((3, 6))}

        (tensors, _), = run(plan, request(1, want="plan_traj,plan_prob"), outputs=["alpha"])
        self.assertEqual(sorted(tensors), ["plan_traj"])

    def test_an_exception_is_a_one_line_error_and_serving_goes_on(self):
        calls = []

        def plan(r):
            calls.append(r.id)
            if len(calls) == 1:
                raise RuntimeError("out of memory\non the GPU")
            return {"plan_traj": np.ones((1, 12, 2))}

        (_, first), (_, second) = run(plan, request(1), request(2))
        self.assertEqual(first["gw.type"], "error")
        self.assertEqual(first["message"], "RuntimeError: out of memory on the GPU")
        self.assertEqual(second["gw.type"], "plan")
        self.assertEqual(second["gw.id"], "2")

    def test_an_undeclared_output_is_refused(self):
        (_, meta), = run(lambda r: {"plan_traj": np.ones((1, 12, 2)), "w_steps": np.ones(3)},
                         request(1))
        self.assertEqual(meta["gw.type"], "error")
        self.assertIn("'w_steps'", meta["message"])

    def test_bye_ends_serving(self):
        replies = run(lambda r: {"plan_traj": np.ones((1, 12, 2))},
                      encode_safetensors({}, {"gw.type": "bye"}), request(1))
        self.assertEqual(replies, [])

    def test_unknown_settings_are_a_mistake_of_the_planner_author(self):
        with self.assertRaises(ValueError):
            serve(lambda r: {}, name="t", settings=["radius"], stdin=io.BytesIO(), stdout=io.BytesIO())


if __name__ == "__main__":
    unittest.main()
