"""Writes the seed inputs of tests/fuzz/corpus (run once; the outputs are committed beside the
crash inputs the fuzzers have found), except the ScenarioNet pickle, which the fuzz test writes
into its build folder (`--only scenarionet`). Small on purpose: libFuzzer mutates small inputs
faster.

    /usr/bin/python3 tests/fuzz/write_seeds.py tests/fuzz/corpus
    /usr/bin/python3 tests/fuzz/write_seeds.py /tmp/seeds --only scenarionet
"""

import json
import os
import pickle
import sys

import numpy as np

import gwscene
from gwscene.safetensors_io import write_safetensors

HERE = os.path.dirname(os.path.abspath(__file__))


def scene_seeds(out):
    w = gwscene.SceneWriter("seed", period=0.5, future_steps=2, description="fuzz seed")
    w.add_map_element("lane_centerline", [[-20, 0], [0, 0], [20, 0]])
    w.add_map_element("lane_divider", [[-20, 1.75], [20, 1.75]])
    w.add_map_element("crosswalk", [[5, -3], [7, -3], [7, 3], [5, 3]])
    w.add_map_element("stop_line", [[4, -1.75], [4, 1.75]])
    for k in range(3):
        agents = [{"id": 7, "class": "car", "size": (4.5, 1.9, 1.5), "pose": (8.0 + k, 3.5, 0.0),
                   "velocity": (2.0, 0.0), "future": [(9.0 + k, 3.5, 0.0), (10.0 + k, 3.5, 0.0)]},
                  {"id": 9, "class": "pedestrian", "size": (0.6, 0.6, 1.7),
                   "pose": (6.0, -2.0 + k, 1.57), "velocity": (0.0, 1.0), "future": []}]
        w.add_frame(timestamp=0.5 * k, ego_pose=(1.0 * k, 0, 0), ego_velocity=(2, 0),
                    ego_future=[(1.0 * k + 1, 0, 0), (1.0 * k + 2, 0, 0)], agents=agents,
                    command="left" if k == 2 else "straight",
                    signals=[(3, ("red", "yellow", "green")[k]), (0, "unknown")])
    w.write(os.path.join(out, "small.gwscene.json"))
    minimal = {"format": "gwscene", "version": 1, "name": "m", "period": 0.5, "future_steps": 1,
               "ego_size": [4, 2, 1.5], "map": [], "frames": [
                   {"timestamp": 0, "command": "straight",
                    "ego": {"pose": [0, 0, 0], "velocity": [0, 0], "acceleration": [0, 0],
                            "future": []}, "agents": []}]}
    with open(os.path.join(out, "minimal.gwscene.json"), "w") as f:
        json.dump(minimal, f)


def safetensors_seeds(out):
    rng = np.random.default_rng(3)
    write_safetensors(os.path.join(out, "three_dtypes.safetensors"),
                      {"a": rng.normal(size=(2, 3)), "b": rng.normal(size=(4,)),
                       "c": np.array([1.0, np.inf, -0.0])},
                      metadata={"format": "seed", "note": "x"}, dtypes={"b": "F16", "c": "BF16"})
    write_safetensors(os.path.join(out, "empty.safetensors"), {})


def bookmark_seeds(out):
    marks = {"version": 1, "bookmarks": [
        {"frame": 3, "flow_t": 0.5, "note": "cut-in",
         "parameters": {"K": 8, "tau": 10.0, "S": 2, "solver": "euler", "strategy": "radius",
                        "graph": "star", "excluded": [4, 12]}},
        {"frame": 0, "flow_t": 1.0, "note": "",
         "parameters": {"K": 1, "tau": 0.5, "S": 64, "solver": "heun", "strategy": "nearest",
                        "graph": "full", "excluded": []}}]}
    with open(os.path.join(out, "two.bookmarks.json"), "w") as f:
        json.dump(marks, f, indent=2)


def _state(x, y, yaw, t, v):
    return (f"<position><point><x>{x}</x><y>{y}</y></point></position>"
            f"<orientation><exact>{yaw}</exact></orientation><time><exact>{t}</exact></time>"
            f"<velocity><exact>{v}</exact></velocity>")


def _bound(tag, y):
    pts = "".join(f"<point><x>{x}</x><y>{y}</y></point>" for x in (0, 30, 60))
    return f"<{tag}>{pts}</{tag}>"


def commonroad_seeds(out):
    lanelets = (f'<lanelet id="1">{_bound("leftBound", 3.5)}{_bound("rightBound", 0)}'
                '<adjacentLeft ref="2" drivingDir="same"/><laneletType>mainCarriageWay</laneletType>'
                '<stopLine><point><x>60</x><y>0</y></point><point><x>60</x><y>3.5</y></point>'
                '<trafficLightRef ref="50"/></stopLine></lanelet>'
                f'<lanelet id="2">{_bound("leftBound", 7)}{_bound("rightBound", 3.5)}'
                '<adjacentRight ref="1" drivingDir="same"/><trafficLightRef ref="50"/></lanelet>'
                '<trafficLight id="50"><cycle><cycleElement><duration>4</duration><color>red'
                '</color></cycleElement><cycleElement><duration>2</duration><color>redYellow'
                '</color></cycleElement><cycleElement><duration>5</duration><color>green</color>'
                '</cycleElement><cycleElement><duration>1</duration><color>inactive</color>'
                '</cycleElement><timeOffset>2</timeOffset></cycle><active>true</active>'
                '</trafficLight>')
    states = "".join(f"<state>{_state(10 + 1.2 * t, 5.2, 0.0, t, 12)}</state>" for t in range(1, 16))
    obstacle = ('<dynamicObstacle id="30"><type>car</type><shape><rectangle><length>4.5</length>'
                f'<width>1.9</width></rectangle></shape><initialState>{_state(10, 5.2, 0.0, 0, 12)}'
                f'</initialState><trajectory>{states}</trajectory></dynamicObstacle>')
    walker = ('<dynamicObstacle id="31"><type>pedestrian</type><shape><circle><radius>0.4</radius>'
              f'</circle></shape><initialState>{_state(40, -1, 1.57, 0, 1)}</initialState>'
              '</dynamicObstacle>')
    problem = ('<planningProblem id="100"><initialState>'
               f'{_state(2, 1.75, 0.0, 0, 10)}<yawRate><exact>0</exact></yawRate>'
               '<slipAngle><exact>0</exact></slipAngle></initialState></planningProblem>')
    xml = ('<?xml version="1.0" encoding="UTF-8"?>\n<commonRoad timeStepSize="0.1" '
           'commonRoadVersion="2020a" benchmarkID="SEED-1_1_T-1" author="gwdebug">'
           f'{lanelets}{obstacle}{walker}{problem}</commonRoad>\n')
    with open(os.path.join(out, "two_lanes.xml"), "w") as f:
        f.write(xml)
    # The 2018b layout: <obstacle> with a role, and a recorded track for the ego to follow.
    old = (xml.replace("<dynamicObstacle", '<obstacle').replace("</dynamicObstacle>", "</obstacle>")
           .replace("<type>", "<role>dynamic</role><type>").replace('"2020a"', '"2018b"'))
    with open(os.path.join(out, "2018b_obstacles.xml"), "w") as f:
        f.write(old)


def scenarionet_seeds(out):
    n = 12
    t = np.arange(n) * 0.1

    def track(x0, vx, kind):
        pos = np.stack([x0 + vx * t, np.full(n, 1.5), np.zeros(n)], axis=1)
        return {"type": kind, "state": {
            "position": pos.astype(np.float32), "heading": np.zeros(n, np.float32),
            "velocity": np.stack([np.full(n, vx), np.zeros(n)], axis=1).astype(np.float32),
            "valid": np.ones(n, bool), "length": np.full(n, 4.5, np.float32),
            "width": np.full(n, 1.9, np.float32), "height": np.full(n, 1.5, np.float32)},
            "metadata": {"track_length": n, "type": kind, "object_id": str(x0)}}
    sc = {"id": "seed", "version": "seed", "length": n,
          "tracks": {"ego": track(0.0, 8.0, "VEHICLE"), "car": track(15.0, 6.0, "VEHICLE"),
                     "ped": track(30.0, 1.0, "PEDESTRIAN")},
          "dynamic_map_states": {},
          "map_features": {"1": {"type": "LANE_SURFACE_STREET",
                                 "polyline": np.array([[0, 0, 0], [50, 0, 0], [100, 0, 0]],
                                                      np.float32)},
                           "2": {"type": "ROAD_LINE_BROKEN_SINGLE_WHITE",
                                 "polyline": np.array([[0, 3.5, 0], [100, 3.5, 0]], np.float32)}},
          "metadata": {"sdc_id": "ego", "scenario_id": "seed", "ts": t, "dataset": "seed",
                       "metadrive_processed": False}}
    with open(os.path.join(out, "three_tracks.pkl"), "wb") as f:
        pickle.dump(sc, f, protocol=4)


def main(argv):
    root = argv[0]
    only = argv[2] if len(argv) == 3 and argv[1] == "--only" else None
    for name, write in (("scene_json", scene_seeds), ("safetensors", safetensors_seeds),
                        ("bookmarks", bookmark_seeds), ("commonroad", commonroad_seeds),
                        ("scenarionet", scenarionet_seeds)):
        if only not in (None, name) or (only is None and name == "scenarionet"):
            continue
        os.makedirs(os.path.join(root, name), exist_ok=True)
        write(os.path.join(root, name))


if __name__ == "__main__":
    main(sys.argv[1:])
