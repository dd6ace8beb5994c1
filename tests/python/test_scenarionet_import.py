"""The ScenarioNet importer's restricted unpickler and malformed files (the checks against the
recorded sample pickles are in shared_data_scenarionet.py)."""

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

    def test_an_implausible_ego_size_is_an_error_not_a_default(self):
        for bad in (0.0, -4.0, 1e9, np.nan):
            sc = safe_pickle.load(self.scenario(np.zeros((3, 2))))
            sc["tracks"]["ego"]["state"]["length"] = np.full(3, bad)
            with self.assertRaises(ImportError_) as cm:
                convert(self.write(pickle.dumps(sc)))
            self.assertIn("tracks.ego.length: the ego's median length over its valid steps is",
                          str(cm.exception))
            self.assertIn("expected (0, 100] m", str(cm.exception))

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

    def test_data_nested_too_deep_is_refused_before_it_is_built(self):
        # A few MB nested a million deep took 8 s and 360 MB to build and walk.
        import time
        for deep in (self._nested_lists(300000), self._nested_marks(5000)):
            path = self.write(deep)
            t0 = time.monotonic()
            with self.assertRaises(safe_pickle.RefusedPickle) as cm:
                safe_pickle.load(path)
            self.assertIn("nested too deep", str(cm.exception))
            self.assertLess(len(str(cm.exception)), 300)
            print(f"refused {len(deep)} bytes in {time.monotonic() - t0:.2f} s")
        # What a scenario holds (batches of 1000, a few levels) still loads.
        wide = {"tracks": {str(i): {"state": {"v": [float(j) for j in range(3)]}} for i in range(3000)}}
        self.assertEqual(len(safe_pickle.load(self.write(pickle.dumps(wide)))["tracks"]), 3000)

    @staticmethod
    def _nested_lists(depth):
        # [[[...]]] as the opcodes themselves: building it with Python would hit the recursion limit.
        return (b"\x80\x04" + b"]" * depth + b"a" * (depth - 1) + b".")

    @staticmethod
    def _nested_marks(depth):
        # ((((...)))) of tuples: MARK opened and closed depth times.
        return b"\x80\x04" + b"(" * depth + b")" + b"t" * (depth - 1) + b"."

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
