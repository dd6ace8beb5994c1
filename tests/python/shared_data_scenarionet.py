"""The ScenarioNet importer against the sample pickles in ../shared/data/scenarionet (read in place,
never copied): counts, positions, headings, validity and futures checked against the source
arrays. Its own ctest entry (python_scenarionet_samples), shown as skipped where the samples are
absent (tests/support/needs_shared_data.sh); the importer's other tests are in
test_scenarionet_import.py."""

import os
import pickle
import tempfile
import unittest

import numpy as np

from gwimport import safe_pickle
from gwimport.scenarionet import command_for, convert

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


if __name__ == "__main__":
    unittest.main()
