"""The ScenarioNet importer against the sample pickles in ../shared/data/scenarionet (read in place,
never copied): counts, positions, headings, validity and futures checked against the source
arrays; the restricted unpickler and malformed files."""

import math
import os
import pickle
import sys
import tempfile
import unittest

import numpy as np

from gwimport import safe_pickle
from gwimport.scenarionet import ImportError_, command_for, convert

ROOT = os.path.join(os.path.dirname(__file__), "..", "..")

DATA = os.environ.get("GW_SHARED_DATA") or os.path.join(ROOT, "..", "shared", "data")
NUSCENES = os.path.join(DATA, "scenarionet", "sd_nuscenes_v1.0-mini_scene-0553.pkl")
WAYMO = os.path.join(DATA, "scenarionet", "sd_waymo_v1.2_eb4b91b10ca94ff2.pkl")


@unittest.skipUnless(os.path.exists(NUSCENES) and os.path.exists(WAYMO),
                     f"the ScenarioNet samples are not in {DATA}")
class SampleScenarios(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.src = {p: safe_pickle.load(p) for p in (NUSCENES, WAYMO)}
        cls.out = {p: convert(p) for p in (NUSCENES, WAYMO)}

    def test_frames_are_every_fifth_source_step(self):
        for path, (w, _, idx) in self.out.items():
            sc = self.src[path]
            ego = sc["tracks"][sc["metadata"]["sdc_id"]]["state"]
            first = int(np.nonzero(ego["valid"])[0][0])
            expected = len(range(first, sc["length"], 5))  # the ego is valid throughout both
            self.assertEqual(len(w.frames), expected, path)
            self.assertEqual(list(idx), list(range(first, first + 5 * expected, 5)))
            ts = sc["metadata"]["ts"]
            for k in (0, 1, len(idx) - 1):
                self.assertAlmostEqual(w.frames[k]["timestamp"], ts[idx[k]] - ts[idx[0]], places=6)

    def test_ego_pose_velocity_and_future_follow_the_sdc_track(self):
        for path, (w, _, idx) in self.out.items():
            sc = self.src[path]
            ego = sc["tracks"][sc["metadata"]["sdc_id"]]["state"]
            for k in (0, 7, len(idx) - 1):
                f = w.frames[k]
                i = idx[k]
                np.testing.assert_allclose(f["ego"]["pose"][:2], ego["position"][i, :2])
                self.assertAlmostEqual(f["ego"]["pose"][2], float(ego["heading"][i]))
                np.testing.assert_allclose(f["ego"]["velocity"], ego["velocity"][i, :2])
                fut = f["ego"]["future"]
                self.assertEqual(len(fut), min(12, len(idx) - 1 - k))
                for j, p in enumerate(fut):
                    np.testing.assert_allclose(p[:2], ego["position"][idx[k + j + 1], :2])
                self.assertEqual(f["command"], command_for(float(ego["heading"][i]), fut))

    def test_agents_appear_and_disappear_with_their_validity(self):
        path = NUSCENES
        sc, (w, _, idx) = self.src[path], self.out[path]
        keys = [k for k in sc["tracks"] if k != sc["metadata"]["sdc_id"]]
        ids = {int(v): k for v, k in w.provenance["track_ids"].items()}
        partial = [k for k in keys if 0 < sc["tracks"][k]["state"]["valid"][idx].sum() < len(idx)]
        self.assertTrue(partial, "the sample has tracks that come and go")
        checked = 0
        for k, frame in enumerate(w.frames):
            present = {ids[a["id"]]: a for a in frame["agents"]}
            for key in partial:
                st = sc["tracks"][key]["state"]
                self.assertEqual(key in present, bool(st["valid"][idx[k]]), (key, k))
                if key in present:
                    a = present[key]
                    np.testing.assert_allclose(a["pose"][:2], st["position"][idx[k], :2])
                    self.assertAlmostEqual(a["pose"][2], float(st["heading"][idx[k]]))
                    self.assertAlmostEqual(a["size"][0], float(np.ravel(st["length"])[idx[k]]))
                    for j, p in enumerate(a["future"]):
                        self.assertTrue(st["valid"][idx[k + j + 1]])
                        np.testing.assert_allclose(p[:2], st["position"][idx[k + j + 1], :2])
                    n = len(a["future"])
                    if k + n + 1 < len(idx) and n < 12:
                        self.assertFalse(st["valid"][idx[k + n + 1]], "a future stops where the track does")
                    checked += 1
        self.assertGreater(checked, 10)

    def test_track_counts_and_classes(self):
        sc, (w, summary, _) = self.src[NUSCENES], self.out[NUSCENES]
        n_tracks = len(sc["tracks"]) - 1
        self.assertEqual(len(w.provenance["track_ids"]), n_tracks)  # all 56 have a known type
        classes = {}
        for f in w.frames:
            for a in f["agents"]:
                classes[a["id"]] = a["class"]
        by_type = {}
        for key, t in sc["tracks"].items():
            if key != sc["metadata"]["sdc_id"]:
                by_type[t["type"]] = by_type.get(t["type"], 0) + 1
        self.assertEqual(sum(c == "pedestrian" for c in classes.values()), by_type["PEDESTRIAN"])
        self.assertEqual(sum(c == "barrier" for c in classes.values()), by_type["TRAFFIC_BARRIER"])
        self.assertEqual(sum(c in ("car", "truck", "bus", "trailer") for c in classes.values()),
                         by_type["VEHICLE"])  # the ego (a VEHICLE too) is not among them
        self.assertIn("56 tracks", summary[1])

    def test_waymo_keeps_its_numeric_track_ids_and_map_types(self):
        sc, (w, summary, _) = self.src[WAYMO], self.out[WAYMO]
        for f in w.frames:
            for a in f["agents"]:
                self.assertIn(str(a["id"]), sc["tracks"])
        types = {m["type"] for m in w.map}
        self.assertEqual(types, {"lane_centerline", "lane_divider", "road_boundary", "crosswalk",
                                 "stop_line"})
        n_cross = sum(1 for m in sc["map_features"].values() if m["type"] == "CROSSWALK")
        self.assertEqual(sum(m["type"] == "crosswalk" for m in w.map), n_cross)
        self.assertIn("1 map features of type STOP_SIGN", summary[-1])

    def test_each_unusable_traffic_light_is_dropped_and_counted_by_its_reason(self):
        import copy
        sc = copy.deepcopy(self.src[WAYMO])
        lights = sc["dynamic_map_states"]
        imported = {tuple(np.round(np.mean(np.asarray(m["points"]), 0), 3))
                    for m in self.out[WAYMO][0].map if m["type"] == "stop_line"}
        usable = [k for k, v in lights.items()
                  if tuple(np.round(np.asarray(v["stop_point"][:2], float), 3)) in imported][:4]
        self.assertEqual(len(usable), 4)
        lights[usable[0]] = "not a record"
        lights[usable[1]]["stop_point"] = [float("nan"), 0.0, 0.0]
        lights[usable[2]]["stop_point"] = np.asarray(lights[usable[2]]["stop_point"]) + 5000.0
        lights[usable[3]]["state"] = {"object_state": "LANE_STATE_STOP"}
        with tempfile.TemporaryDirectory() as d:
            path = os.path.join(d, "broken_lights.pkl")
            with open(path, "wb") as f:
                pickle.dump(sc, f)
            _, summary, _ = convert(path)
        text = "\n".join(summary)
        self.assertIn("9 traffic lights", summary[3])
        for reason in ("1 traffic lights that are not records",
                       "1 traffic lights without a stop point",
                       "1 traffic lights whose lane is not in the map",
                       "1 traffic lights without per-step states"):
            self.assertIn(reason, text)
        self.assertRegex(text, r"1 traffic lights farther than \d+ m from the ego")

    def test_waymo_traffic_lights_become_stop_lines_with_a_state_per_frame(self):
        sc, (w, summary, idx) = self.src[WAYMO], self.out[WAYMO]
        lights = sc["dynamic_map_states"]
        self.assertEqual(len(lights), 14)
        self.assertIn("13 traffic lights", summary[3])
        self.assertIn("1 traffic lights whose lane is not in the map", summary[-1])
        stop_lines = {m["id"]: m for m in w.map if m["type"] == "stop_line"}
        self.assertEqual(len(stop_lines), 13)
        # Each stop line is centred on its light's stop point, and every frame reports each light
        # in the state of its source step (none where the light was not seen).
        centres = [np.mean(np.asarray(m["points"]), 0) for m in stop_lines.values()]
        expected = {"LANE_STATE_STOP": "red", "LANE_STATE_ARROW_STOP": "red",
                    "LANE_STATE_CAUTION": "yellow", "LANE_STATE_ARROW_CAUTION": "yellow",
                    "LANE_STATE_GO": "green", "LANE_STATE_ARROW_GO": "green",
                    "LANE_STATE_UNKNOWN": "unknown"}
        matched = 0
        for light in lights.values():
            stop = np.asarray(light["stop_point"])[:2]
            near = [i for i, c in zip(stop_lines, centres) if np.hypot(*(c - stop)) < 1e-6]
            if not near:
                continue
            matched += 1
            for k, f in enumerate(w.frames):
                got = {s["map_id"]: s["state"] for s in f.get("signals", [])}
                raw = light["state"]["object_state"][int(idx[k])]  # None: not seen then
                self.assertEqual(got.get(near[0]), None if raw is None else expected[raw])
        self.assertEqual(matched, 13)

    def test_nuscenes_ego_size_swap_is_undone(self):
        w, summary, _ = self.out[NUSCENES]
        self.assertGreater(w.ego_size[0], w.ego_size[1])
        self.assertTrue(w.provenance["ego_length_width_swapped"])

    def test_map_pieces_are_local(self):
        for path, (w, _, _) in self.out.items():
            for m in w.map:
                if m["type"] == "crosswalk":
                    continue
                pts = np.asarray(m["points"])
                length = np.hypot(*(pts[1:] - pts[:-1]).T).sum()
                seg = np.hypot(*(pts[1:] - pts[:-1]).T).max()
                self.assertLess(length, 30.0 + seg + 1e-6)


class _Evil:
    def __reduce__(self):
        return (os.system, ("echo pwned",))


class _ArrayState:
    """Pickles as numpy does, with the shape, dtype and data given (which numpy would not write)."""

    def __init__(self, shape, dtype, data, declared=(0,)):
        self.args = (shape, dtype, data, declared)

    def __reduce__(self):
        shape, dtype, data, declared = self.args
        return (np.core.multiarray._reconstruct, (np.ndarray, declared, b"b"),
                (1, shape, np.dtype(dtype), False, data))


def _nested_references(depth):
    x = [0.0, 0.0, 0.0]
    for _ in range(depth):
        x = [x, x]  # each level names the one below twice: a tiny file, 2**depth values
    return x


class RestrictedUnpickler(unittest.TestCase):
    def write(self, data):
        fd, path = tempfile.mkstemp(suffix=".pkl")
        with os.fdopen(fd, "wb") as f:
            f.write(data)
        self.addCleanup(os.remove, path)
        return path

    def test_code_in_a_pickle_is_refused_before_it_runs(self):
        path = self.write(pickle.dumps({"x": _Evil()}))
        with self.assertRaises(safe_pickle.RefusedPickle) as cm:
            safe_pickle.load(path)
        msg = str(cm.exception)
        self.assertIn(path, msg)
        self.assertIn("posix.system", msg)

    def test_numpy_arrays_and_defaultdicts_load(self):
        from collections import defaultdict
        d = defaultdict(int, {"a": np.arange(3.0)})
        for protocol in (2, 3, 4, 5):  # 5 pickles arrays as buffers, 2 names builtins and bytes oddly
            path = self.write(pickle.dumps({"d": d, "s": np.float64(2.5), "b": b"\x00\xff",
                                            "set": {1}, "m": np.ones((2, 3), np.float32).T},
                                           protocol=protocol))
            out = safe_pickle.load(path)
            np.testing.assert_array_equal(out["d"]["a"], np.arange(3.0))
            np.testing.assert_array_equal(out["m"], np.ones((3, 2)))
            self.assertEqual(out["s"], 2.5)
            self.assertEqual(out["b"], b"\x00\xff")
            self.assertEqual(out["set"], {1})

    def test_truncated_pickle_is_an_error_naming_the_file(self):
        path = self.write(pickle.dumps({"a": np.zeros(100)})[:50])
        with self.assertRaises(safe_pickle.RefusedPickle) as cm:
            safe_pickle.load(path)
        self.assertIn("not a complete pickle", str(cm.exception))

    def test_scenario_errors_name_the_field(self):
        path = self.write(pickle.dumps({"tracks": {}, "metadata": {"sdc_id": "ego"},
                                        "map_features": {}, "length": 3}))
        with self.assertRaises(ImportError_) as cm:
            convert(path)
        self.assertIn("metadata.sdc_id: 'ego' is not a track", str(cm.exception))
        state = {"position": np.zeros((3, 3)), "heading": np.zeros(2), "velocity": np.zeros((3, 2)),
                 "valid": np.ones(3, bool), "length": np.ones(3), "width": np.ones(3)}
        path = self.write(pickle.dumps({"tracks": {"ego": {"type": "VEHICLE", "state": state}},
                                        "metadata": {"sdc_id": "ego", "ts": np.arange(3) * 0.1},
                                        "map_features": {}, "length": 3}))
        with self.assertRaises(ImportError_) as cm:
            convert(path)
        self.assertIn("tracks['ego'].state.heading: expected 3 rows", str(cm.exception))
        self.assertEqual(command_for(0.0, [(0, 0, math.radians(30))]), "left")

    def scenario(self, position):
        state = {"position": position, "heading": np.zeros(3), "velocity": np.zeros((3, 2)),
                 "valid": np.ones(3, bool), "length": np.ones(3) * 4, "width": np.ones(3) * 2}
        return self.write(pickle.dumps({"tracks": {"ego": {"type": "VEHICLE", "state": state}},
                                        "metadata": {"sdc_id": "ego", "ts": np.arange(3) * 0.5},
                                        "map_features": {}, "length": 3}))

    def test_non_finite_or_far_positions_name_the_track_and_step(self):
        for bad in (np.nan, np.inf, 1e12):
            pos = np.zeros((3, 2))
            pos[2, 1] = bad
            with self.assertRaises(ImportError_) as cm:
                convert(self.scenario(pos))
            self.assertIn("tracks['ego'].state.position: step 2 is", str(cm.exception))
            self.assertIn("expected finite values within +-1e+07", str(cm.exception))

    def test_map_features_of_the_wrong_kind_are_an_error_not_an_empty_map(self):
        sc = safe_pickle.load(self.scenario(np.zeros((3, 2))))
        sc["map_features"] = [{"type": "LANE_SURFACE_STREET", "polyline": np.zeros((2, 3))}]
        with self.assertRaises(ImportError_) as cm:
            convert(self.write(pickle.dumps(sc)))
        self.assertIn("map_features: expected a dict of features by id, found list", str(cm.exception))

    def test_a_scene_name_too_long_for_a_file_name_is_an_error(self):
        # Found by tests/fuzz/fuzz_scenarionet.py: it was "[Errno 36] File name too long".
        import subprocess
        sc = safe_pickle.load(self.scenario(np.zeros((3, 2))))
        sc["metadata"]["scenario_id"] = "x" * 5000
        path = self.write(pickle.dumps(sc))
        r = subprocess.run([sys.executable, "-m", "gwimport.scenarionet", path, "-o", tempfile.mkdtemp()],
                           capture_output=True, text=True,
                           env=dict(os.environ, PYTHONPATH=os.path.join(ROOT, "python")))
        self.assertEqual(r.returncode, 1, r.stderr)
        self.assertIn(path + ": metadata.scenario_id: gives a scene name of 5012 bytes, more than the "
                      "200", r.stderr)

    def test_unforeseen_input_is_one_line_not_a_traceback(self):
        import subprocess
        path = self.write(pickle.dumps({"tracks": {"ego": {"type": "VEHICLE", "state": {
            "position": np.zeros((3, 2)), "heading": np.zeros(3), "velocity": np.zeros((3, 2)),
            "valid": np.ones(3, bool), "length": "four", "width": np.ones(3)}}},
            "metadata": {"sdc_id": "ego\x1b[31m", "ts": np.arange(3) * 0.5},
            "map_features": [], "length": 3}))
        out = tempfile.mkdtemp()
        r = subprocess.run([sys.executable, "-m", "gwimport.scenarionet", path, "-o", out],
                           capture_output=True, text=True,
                           env=dict(os.environ, PYTHONPATH=os.path.join(ROOT, "python")))
        self.assertEqual(r.returncode, 1, r.stderr)
        lines = r.stderr.strip().splitlines()
        self.assertEqual(len(lines), 1, r.stderr)
        self.assertTrue(lines[0].startswith("error: " + path), lines[0])
        self.assertNotIn("\x1b", lines[0])  # escaped, not sent to the terminal

    def refusal(self, obj):
        path = self.write(pickle.dumps(obj, protocol=4))
        with self.assertRaises(safe_pickle.RefusedPickle) as cm:
            safe_pickle.load(path)
        self.assertTrue(str(cm.exception).startswith(path + ": "), str(cm.exception))
        return str(cm.exception)

    def test_arrays_that_declare_more_than_their_data_are_refused(self):
        self.assertIn("element type '|V0' (itemsize 0)",
                      self.refusal({"p": _ArrayState((3,), "V0", b"")}))
        self.assertIn("declares shape (100000000,), more than 33554432 elements",
                      self.refusal({"p": _ArrayState((10**8,), "V0", b"")}))
        self.assertIn("declares shape (1000000000,)",
                      self.refusal(_ArrayState((0,), "f8", b"", declared=(10**9,))))
        self.assertIn("comes with 8 bytes of data", self.refusal(_ArrayState((4,), "f8", b"\0" * 8)))
        self.assertIn("a scenario holds booleans, numbers and strings",
                      self.refusal(_ArrayState((1,), "V8", b"\0" * 8)))

    def test_allowed_names_used_otherwise_are_refused(self):
        import codecs

        class Encode:
            def __reduce__(self):
                return (codecs.encode, ("abc", "utf-8"))

        class BadState:
            def __reduce__(self):
                return (np.core.multiarray._reconstruct, (np.ndarray, (0,), b"b"), "garbage")

        self.assertIn("_codecs.encode is allowed only to make bytes from latin-1 text",
                      self.refusal({"x": Encode()}))
        self.assertIn("an array's state is not numpy's (shape, dtype, order, data)",
                      self.refusal({"x": BadState()}))

    def test_a_memo_slot_no_pickler_writes_is_refused(self):
        data = bytearray(pickle.dumps({"tracks": {}, "metadata": {}}, protocol=4))
        at = data.index(pickle.MEMOIZE)
        data[at:at + 1] = pickle.LONG_BINPUT + (175726962).to_bytes(4, "little")
        path = self.write(bytes(data))
        with self.assertRaises(safe_pickle.RefusedPickle) as cm:
            safe_pickle.load(path)
        self.assertRegex(str(cm.exception), path + ": memo slot 175726962 at opcode [0-9]+: not "
                         "written by a pickler")

    def test_the_same_data_named_over_and_over_is_refused(self):
        self.assertIn("following its references gives more than 8388608 values",
                      self.refusal({"map_features": {"1": {"polyline": _nested_references(40)}}}))
        shared = b"\0" * (8 << 20)
        self.assertIn("its arrays add up to more than 2147483648 bytes",
                      self.refusal([_ArrayState((1 << 20,), "f8", shared) for _ in range(300)]))
        loop = []
        loop.append(loop)
        self.assertIn("a container holds itself", self.refusal({"tracks": loop}))

    def test_shared_references_within_the_limits_load(self):
        out = safe_pickle.load(self.write(pickle.dumps({"a": _nested_references(10)})))
        self.assertEqual(np.asarray(out["a"]).shape, (2,) * 10 + (3,))


if __name__ == "__main__":
    unittest.main()
