"""A seeded mutation fuzzer for the ScenarioNet importer (atheris is not packaged for Debian).

First replays every file of the corpus folder (the seeds) and the inputs it once failed on,
rebuilt in code from the first seed (regression_cases), then mutates them for --seconds: byte-level
(bit flips, random bytes, cut, duplicated and spliced chunks, interesting integers) and structural
(a random field of the unpickled scenario replaced by NaN, huge numbers, wrong types, deep nesting, shared references).
Each input runs through the importer's command line in this process and must end in exit code 0,
or 1 with one line "error: FILE...", within --case-seconds and the address-space cap; anything
else (a traceback, a hang, a second line) is written to --crashes and fails the run.

    /usr/bin/python3 tests/fuzz/write_seeds.py /tmp/seeds --only scenarionet
    /usr/bin/python3 tests/fuzz/fuzz_scenarionet.py --seconds 60 --corpus /tmp/seeds/scenarionet
"""

import argparse
import contextlib
import hashlib
import io
import os
import pickle
import random
import resource
import signal
import shutil
import sys
import tempfile
import time
import traceback

import numpy as np

from gwimport import safe_pickle, scenarionet

HERE = os.path.dirname(os.path.abspath(__file__))

INTERESTING_BYTES = [0x00, 0x01, 0x7F, 0x80, 0xFF, ord("("), ord("."), ord("h"), ord("q")]


class CaseTimeout(Exception):
    pass


def _alarm(signum, frame):
    raise CaseTimeout()


class _DtypeState:
    """A dtype whose pickled state numpy's dtype.__setstate__ answers with a SystemError."""

    def __reduce__(self):
        return (np.dtype, ("V8", False, True), (1, "<", None, None, ("a", "b"), -1, -1, 0))


def regression_cases(seed):
    """Inputs the fuzzer once failed on, rebuilt from the seed scenario (bytes of a pickle)."""
    cases = {}
    sc = safe_pickle.loads(seed, "seed")
    # Protocol 5 with the first bytearray declaring 2^60 bytes: CPython's unpickler failed, then
    # printed "SystemError: deallocated bytearray object has exported buffers" past our line.
    data = bytearray(pickle.dumps(sc, protocol=5))
    at = data.index(b"\x96")  # BYTEARRAY8, then its 8-byte length
    data[at + 1:at + 9] = (1 << 60).to_bytes(8, "little")
    cases["truncated-protocol-5-bytearray"] = bytes(data)
    # numpy's own SystemError for a malformed dtype state escaped as a traceback.
    bad = safe_pickle.loads(seed, "seed")
    bad["metadata"]["dtype_field"] = _DtypeState()
    cases["dtype-state-system-error"] = pickle.dumps(bad, protocol=4)
    # A NaN length: numpy's "invalid value encountered in cast" warning came before the error.
    nan = safe_pickle.loads(seed, "seed")
    nan["tracks"]["ego"]["state"]["length"] = nan["tracks"]["ego"]["state"]["length"].copy()
    nan["tracks"]["ego"]["state"]["length"][2] = np.nan
    cases["nan-length-cast-warning"] = pickle.dumps(nan, protocol=4)
    # A memo slot numbered 175,726,962: CPython allocated a 1.4 GB memo, 7 s (the case limit is 5).
    data = bytearray(pickle.dumps(sc, protocol=4))
    at = data.index(pickle.MEMOIZE)
    data[at:at + 1] = pickle.LONG_BINPUT + (175726962).to_bytes(4, "little")
    cases["sparse-memo-slot"] = bytes(data)
    # An array order given as an array: numpy's FutureWarning about the comparison came first.

    class OddOrder:
        def __reduce__(self):
            return (np.core.numeric._frombuffer,
                    (bytearray(48), np.dtype("<f4"), (12,), np.array([1, 2])))

    odd = safe_pickle.loads(seed, "seed")
    odd["tracks"]["ego"]["state"]["length"] = OddOrder()
    cases["array-order-future-warning"] = pickle.dumps(odd, protocol=5)
    return cases


def mutate_bytes(rng, data, others):
    b = bytearray(data)
    for _ in range(rng.randint(1, 4)):
        op = rng.randrange(7)
        if not b:
            b = bytearray(rng.randbytes(8))
        i = rng.randrange(len(b))
        if op == 0:
            b[i] ^= 1 << rng.randrange(8)
        elif op == 1:
            b[i] = rng.randrange(256)
        elif op == 2:
            b[i] = rng.choice(INTERESTING_BYTES)
        elif op == 3:
            del b[i:i + rng.randint(1, 64)]
        elif op == 4:
            j = rng.randrange(len(b))
            b[i:i] = b[j:j + rng.randint(1, 64)]
        elif op == 5 and others:
            other = rng.choice(others)
            j = rng.randrange(len(other))
            b = b[:i] + bytearray(other[j:])
        else:
            b[i:i + 4] = rng.choice([b"\xff\xff\xff\x7f", b"\x00\x00\x00\x80", b"\x00\x00\x00\x00",
                                     b"\xff\xff\xff\xff"])
    return bytes(b)


def _paths(obj, prefix=(), out=None, depth=0):
    out = [] if out is None else out
    if depth > 8:
        return out
    if isinstance(obj, dict):
        for k, v in obj.items():
            out.append(prefix + (k,))
            _paths(v, prefix + (k,), out, depth + 1)
    elif isinstance(obj, list):
        for i, v in enumerate(obj[:8]):
            out.append(prefix + (i,))
            _paths(v, prefix + (i,), out, depth + 1)
    return out


def _hostile_value(rng, old):
    nested = [0.0]
    for _ in range(rng.choice([10, 200, 2000])):
        nested = [nested]
    choices = [
        float("nan"), float("inf"), -1, 0, 2 ** 70, 1e300, -1e19, "", "\x1b[31mred\x00", "x" * 5000,
        None, [], {}, (), True, nested, b"\x00" * 3, set(),
        np.zeros((0,), np.float32), np.full((3, 3), np.nan, np.float32),
        np.full((4, 2), 1e12, np.float64), np.zeros((2, 2, 2), np.float32),
        np.array(["a", "b"]), np.arange(5, dtype=np.int64), np.ones(3, bool),
    ]
    if isinstance(old, np.ndarray) and old.size:
        a = old.copy()
        if a.dtype.kind == "f":
            a.flat[rng.randrange(a.size)] = rng.choice([np.nan, np.inf, -np.inf, 1e30, -0.0])
            choices.append(a)
        choices += [old[: rng.randrange(old.shape[0] + 1)], old.reshape(-1), old.T.copy()]
    return rng.choice(choices)


def mutate_structure(rng, data):
    try:
        obj = safe_pickle.loads(data, "mutant")
    except Exception:
        return None
    paths = _paths(obj)
    if not paths:
        return None
    for _ in range(rng.randint(1, 3)):
        path = rng.choice(paths)
        parent = obj
        try:
            for key in path[:-1]:
                parent = parent[key]
            old = parent[path[-1]]
            if rng.random() < 0.15 and isinstance(parent, dict):
                del parent[path[-1]]
            elif rng.random() < 0.1:
                parent[path[-1]] = [old] * rng.choice([2, 1000])  # one object named many times
            else:
                parent[path[-1]] = _hostile_value(rng, old)
        except (KeyError, IndexError, TypeError, ValueError, OverflowError):
            continue  # the path ran into a value an earlier replacement changed
    try:
        return pickle.dumps(obj, protocol=rng.choice([2, 4, 5]))
    except (RecursionError, pickle.PicklingError, TypeError, ValueError):
        return None


def run_case(data, work, case_seconds):
    """None if the importer answered correctly, else what went wrong."""
    path = os.path.join(work, "case.pkl")
    with open(path, "wb") as f:
        f.write(data)
    out_dir = os.path.join(work, "out")
    err = io.StringIO()
    signal.alarm(case_seconds)
    try:
        with contextlib.redirect_stdout(io.StringIO()), contextlib.redirect_stderr(err):
            code = scenarionet.main([path, "-o", out_dir, "--force"])
    except CaseTimeout:
        return f"took more than {case_seconds} s"
    except BaseException:  # noqa: B902 - anything escaping main() is the bug being looked for
        return "exception escaped:\n" + traceback.format_exc()
    finally:
        signal.alarm(0)
    lines = err.getvalue().splitlines()
    if code == 0:
        return None if not lines else f"exit 0 with stderr: {err.getvalue()[:500]}"
    if code != 1:
        return f"exit code {code}"
    if len(lines) != 1 or not lines[0].startswith("error: " + path):
        return f"exit 1 without one line naming the file: {err.getvalue()[:800]!r}"
    return None


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seconds", type=float, default=10)
    ap.add_argument("--seed", type=int, default=None, help="default: from the clock (printed)")
    ap.add_argument("--corpus", required=True, help="folder of seed and regression .pkl files")
    ap.add_argument("--crashes", default=".", help="folder for inputs that fail")
    ap.add_argument("--case-seconds", type=int, default=5)
    ap.add_argument("--memory-mb", type=int, default=3072, help="address-space cap")
    a = ap.parse_args(argv)
    seed = a.seed if a.seed is not None else int(time.time())
    rng = random.Random(seed)
    limit = a.memory_mb << 20
    resource.setrlimit(resource.RLIMIT_AS, (limit, limit))
    signal.signal(signal.SIGALRM, _alarm)
    sys.setrecursionlimit(10000)
    corpus = []
    for name in sorted(os.listdir(a.corpus)):
        with open(os.path.join(a.corpus, name), "rb") as f:
            corpus.append((name, f.read()))
    if not corpus:
        print(f"error: {a.corpus}: no corpus files", file=sys.stderr)
        return 2
    os.makedirs(a.crashes, exist_ok=True)
    work = tempfile.mkdtemp(prefix="gw-fuzz-scenarionet-")
    failures = 0

    def record(data, problem, origin):
        nonlocal failures
        failures += 1
        name = "scenarionet-" + hashlib.sha1(data).hexdigest()[:16] + ".pkl"
        with open(os.path.join(a.crashes, name), "wb") as f:
            f.write(data)
        print(f"FAIL ({origin}): {problem}\n  input kept as {os.path.join(a.crashes, name)}")

    try:
        regressions = regression_cases(corpus[0][1])
        for name, data in corpus + sorted(regressions.items()):
            problem = run_case(data, work, a.case_seconds)
            if problem:
                record(data, problem, f"corpus {name}")
        pool = [d for _, d in corpus]
        runs = 0
        start = time.monotonic()
        while time.monotonic() - start < a.seconds and failures < 10:
            parent = rng.choice(pool)
            data = mutate_structure(rng, parent) if rng.random() < 0.5 else None
            if data is None:
                data = mutate_bytes(rng, parent, pool)
            problem = run_case(data, work, a.case_seconds)
            runs += 1
            if problem:
                record(data, problem, f"seed {seed}, run {runs}")
            elif len(pool) < 200 and rng.random() < 0.05:
                pool.append(data)  # a mutant that works is a parent for later ones
    finally:
        shutil.rmtree(work, ignore_errors=True)
    print(f"fuzz_scenarionet: seed {seed}, {len(corpus)} corpus files, {runs} mutated inputs in "
          f"{time.monotonic() - start:.0f} s, {failures} failures")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
