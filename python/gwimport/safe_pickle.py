"""Loading pickles that should hold plain data only.

Unpickling calls whatever importable callable the file names, so a pickle from elsewhere can run
code. The loader here resolves only the names a ScenarioNet scenario needs (numpy arrays, dtypes
and scalars, defaultdict) and refuses every other one before it is imported.

A few hundred bytes of pickle can also describe gigabytes: an array of a zero-size dtype that
declares 1e8 elements, or containers that name the same object again and again (the memo), which
a reader then walks once per reference. So the loader bounds what it builds (LIMITS) and checks,
after loading, the size of the data as a reader that follows every reference would see it.
"""

import collections
import io
import os
import pickle
import pickletools

import numpy as np

ALLOWED = {
    ("numpy.core.multiarray", "_reconstruct"),
    ("numpy._core.multiarray", "_reconstruct"),
    ("numpy.core.numeric", "_frombuffer"),   # arrays, pickle protocol 5
    ("numpy._core.numeric", "_frombuffer"),
    ("_codecs", "encode"),                     # bytes, pickle protocol 2
    ("numpy.core.multiarray", "scalar"),
    ("numpy._core.multiarray", "scalar"),
    ("numpy", "ndarray"),
    ("numpy", "dtype"),
    ("collections", "defaultdict"),
    ("collections", "OrderedDict"),
    ("builtins", "int"),
    ("builtins", "float"),
    ("builtins", "str"),
    ("builtins", "list"),
    ("builtins", "dict"),
    ("builtins", "set"),
    ("builtins", "tuple"),
    ("builtins", "bool"),
}
# Protocols 0-2 name the builtins module by its Python 2 name.
ALLOWED |= {("__builtin__", name) for module, name in set(ALLOWED) if module == "builtins"}
ALLOWED.add(("__builtin__", "long"))

# What a scenario may hold. A real ScenarioNet scenario is a few MB with well under a million
# values; these bounds are two orders of magnitude above that.
LIMITS = {
    "file_bytes": 1 << 30,          # the pickle file itself
    "array_elements": 1 << 25,      # one array
    "array_bytes_total": 2 << 30,   # all arrays built while loading
    "expanded_values": 1 << 23,     # values seen by a reader that follows every reference
    "nesting": 1000,                # open marks: containers within containers
    "stack": 50000,                 # the unpickler's stack (open containers, 1000-item batches)
}

# Array element types a scenario uses: booleans, numbers, fixed-size strings.
_ARRAY_KINDS = "biufSU"


class RefusedPickle(ValueError):
    """The file is not a plain-data pickle (or not a complete one)."""


class _Budget:
    def __init__(self):
        self.array_bytes = 0


_budget = _Budget()


def _check_dtype(dtype):
    if not isinstance(dtype, np.dtype):
        raise RefusedPickle(f"an array's element type is a {type(dtype).__name__}, not a dtype")
    if dtype.kind == "O":
        return
    if dtype.kind not in _ARRAY_KINDS or dtype.fields is not None or dtype.subdtype is not None \
            or dtype.itemsize == 0:
        raise RefusedPickle(f"an array has element type {dtype.str!r} (itemsize "
                            f"{dtype.itemsize}); a scenario holds booleans, numbers and strings")


def _count_elements(shape):
    if not isinstance(shape, tuple) or not all(isinstance(n, int) and n >= 0 for n in shape):
        raise RefusedPickle(f"an array's shape is {shape!r:.80}, not a tuple of sizes")
    count = 1
    for n in shape:
        count *= n
        if count > LIMITS["array_elements"]:
            raise RefusedPickle(f"an array declares shape {shape!r:.80}, more than "
                                f"{LIMITS['array_elements']} elements")
    return count


def _charge(count, dtype):
    _budget.array_bytes += count * max(dtype.itemsize, 8)
    if _budget.array_bytes > LIMITS["array_bytes_total"]:
        raise RefusedPickle(f"its arrays add up to more than {LIMITS['array_bytes_total']} bytes")


class _CheckedArray(np.ndarray):
    """An ndarray whose pickled state is checked before numpy builds it; load() hands back plain
    ndarrays."""

    def __setstate__(self, state):
        if not isinstance(state, tuple) or len(state) not in (4, 5):
            raise RefusedPickle("an array's state is not numpy's (shape, dtype, order, data)")
        shape, dtype, _, data = state[-4:]
        count = _count_elements(shape)
        _check_dtype(dtype)
        if dtype.kind == "O":
            if not isinstance(data, list) or len(data) != count:
                raise RefusedPickle("an object array's data is not a list of its elements")
        elif not isinstance(data, (bytes, bytearray)) or len(data) != count * dtype.itemsize:
            raise RefusedPickle(f"an array of shape {shape!r:.80} and type {dtype.str!r} comes "
                                f"with {len(data) if hasattr(data, '__len__') else '?'} bytes of data")
        _charge(count, dtype)
        if isinstance(data, bytearray):
            # numpy views a bytearray without holding it; freed first (a later opcode failing),
            # CPython reports it on stderr, past our one-line error. bytes are held.
            state = state[:-1] + (bytes(data),)
        super().__setstate__(state)


def _reconstruct(subtype, shape, dtype):
    if subtype is not np.ndarray:
        raise RefusedPickle("an array of a type other than numpy.ndarray")
    if isinstance(dtype, (bytes, str)):
        try:
            dtype = np.dtype(dtype)
        except TypeError:
            raise RefusedPickle(f"an array's element type {dtype!r:.40} is not a dtype") from None
    count = _count_elements(tuple(shape) if isinstance(shape, list) else shape)
    _check_dtype(dtype)
    _charge(count, dtype)
    return np.ndarray.__new__(_CheckedArray, shape, dtype)


def _frombuffer(buffer, dtype, shape, order):
    if not isinstance(buffer, (bytes, bytearray)):
        raise RefusedPickle("an array's data is not in the file (out-of-band buffers are not read)")
    _check_dtype(dtype)
    if dtype.kind == "O":
        raise RefusedPickle("an object array given as raw bytes")
    count = _count_elements(tuple(shape) if isinstance(shape, list) else shape)
    if len(buffer) != count * dtype.itemsize or not isinstance(order, str) or order not in "CF" \
            or len(order) != 1:
        raise RefusedPickle(f"an array of shape {shape!r:.80} and type {dtype.str!r} comes with "
                            f"{len(buffer)} bytes of data")
    _charge(count, dtype)
    # A copy: an array viewing the unpickler's own bytearray keeps it exported, and CPython
    # reports (on stderr, past our one-line error) freeing it when a later opcode fails.
    return np.frombuffer(bytes(buffer), dtype=dtype).reshape(shape, order=order).copy()


def _latin1_bytes(text, encoding):
    if not isinstance(text, str) or encoding not in ("latin1", "latin-1"):
        raise RefusedPickle("_codecs.encode is allowed only to make bytes from latin-1 text")
    return text.encode("latin1")


def _scalar(dtype, data=None):
    _check_dtype(dtype)
    return np.core.multiarray.scalar(dtype, data) if data is not None else \
        np.core.multiarray.scalar(dtype)


_RESOLVED = {
    "_reconstruct": _reconstruct,
    "_frombuffer": _frombuffer,
    "encode": _latin1_bytes,
    "scalar": _scalar,
    "ndarray": np.ndarray,
    "dtype": np.dtype,
    "defaultdict": collections.defaultdict,
    "OrderedDict": collections.OrderedDict,
    "int": int, "float": float, "str": str, "list": list, "dict": dict, "set": set,
    "tuple": tuple, "bool": bool, "long": int,
}


class _Unpickler(pickle.Unpickler):
    def find_class(self, module, name):
        if (module, name) not in ALLOWED:
            raise RefusedPickle(f"pickle names {module}.{name}, which a scenario does not need; "
                                f"refusing to load it (only numpy arrays and containers are allowed)")
        return _RESOLVED[name]


def _children(x):
    if isinstance(x, dict):
        return list(x.keys()) + list(x.values())
    if isinstance(x, (list, tuple, set, frozenset)):
        return list(x)
    if isinstance(x, np.ndarray) and x.dtype.kind == "O":
        return list(x.flat)
    return []


def _own_values(x):
    if isinstance(x, np.ndarray):
        return max(int(x.size), 1)
    if isinstance(x, (dict, list, tuple, set, frozenset)):
        return len(x) + 1
    return 1


def _plain(x, replaced):
    """x with every checked array inside it replaced by a plain ndarray (children first)."""
    if isinstance(x, _CheckedArray):
        return x.view(np.ndarray)
    if isinstance(x, list):
        for i, v in enumerate(x):
            if id(v) in replaced:
                x[i] = replaced[id(v)]
    elif isinstance(x, dict):
        for k, v in x.items():
            if id(v) in replaced:
                x[k] = replaced[id(v)]
    elif isinstance(x, tuple) and any(id(v) in replaced for v in x):
        return tuple(replaced.get(id(v), v) for v in x)
    return x


def _checked_tree(root):
    """root with plain arrays; RefusedPickle if following every reference (as a reader of the
    scenario does) would visit more than LIMITS['expanded_values'] values, or never end."""
    limit = LIMITS["expanded_values"]
    expanded = {}   # id -> values under it, counted once per reference
    replaced = {}   # id -> the object that takes its place
    on_path = set()
    keep = []       # keeps every visited object alive, so ids stay unique
    stack = [(root, False)]
    while stack:
        x, children_done = stack.pop()
        key = id(x)
        if children_done:
            on_path.discard(key)
            kids = _children(x)
            total = _own_values(x) + sum(expanded[id(c)] for c in kids)
            if total > limit:
                raise RefusedPickle(f"following its references gives more than {limit} values "
                                    "(the same data named over and over)")
            expanded[key] = total
            new = _plain(x, replaced)
            if new is not x:
                replaced[key] = new
                keep.append(new)
            continue
        if key in expanded:
            continue
        if key in on_path:
            raise RefusedPickle("a container holds itself (a reference cycle)")
        on_path.add(key)
        keep.append(x)
        stack.append((x, True))
        for c in _children(x):
            if id(c) not in expanded:
                stack.append((c, False))
    return replaced.get(id(root), root)


def _stack_depth_after(op, depth, marks):
    """The unpickler's stack depth (not counting marks) after `op`; `marks` holds the depth at
    each open mark."""
    before, after = op.stack_before, op.stack_after
    if pickletools.markobject in after:
        marks.append(depth)
        return depth
    if pickletools.stackslice in before:
        below = before.index(pickletools.markobject)  # items under the mark that op also takes
        start = marks.pop() if marks else 0
        return max(0, start - below + len(after))
    return max(0, depth - len(before) + len(after))


def _short(e):
    return f"{type(e).__name__}: {str(e)[:200]}"


def load(path):
    """The object in the pickle file at path; RefusedPickle (with the path) on anything else."""
    size = os.stat(path).st_size
    if size > LIMITS["file_bytes"]:
        raise RefusedPickle(f"{path}: {size} bytes, more than the {LIMITS['file_bytes']} a "
                            "scenario pickle may have")
    with open(path, "rb") as f:
        data = f.read(LIMITS["file_bytes"] + 1)
    return loads(data, path)


def loads(data, path):
    """The object pickled in data (read from the file at path, which names it in errors)."""
    try:
        # Every opcode's argument must be in the file before anything is built: CPython's
        # unpickler, given a bytearray longer than the data, fails and then prints a SystemError
        # of its own on stderr. The scan is quick (a 4 MB scenario in about 40 ms).
        # Memo slots are numbered as objects are stored; CPython sizes its memo by the largest
        # number it is given, so one LONG_BINPUT 175726962 in a 4 kB file costs 1.4 GB and
        # seconds. Picklers number from 0 up, never past the opcodes before.
        # The unpickler's stack grows with every container still open: its depth is how deep
        # the data nests. A few MB nested a million deep take seconds and hundreds of MB to
        # build and walk; the scan refuses them first.
        depth, marks = 0, []
        for count, (op, arg, _) in enumerate(pickletools.genops(data)):
            if op.name in ("PUT", "BINPUT", "LONG_BINPUT") and int(arg) > count:
                raise RefusedPickle(f"{path}: memo slot {arg} at opcode {count}: not written by a "
                                    "pickler (refused: it would allocate a memo that large)")
            depth = _stack_depth_after(op, depth, marks)
            if len(marks) > LIMITS["nesting"] or depth > LIMITS["stack"]:
                raise RefusedPickle(f"{path}: nested too deep at opcode {count} ({len(marks)} "
                                    f"open containers, {depth} values pending; a scenario nests "
                                    "a few levels)")
    except RefusedPickle:
        raise
    except (ValueError, EOFError, UnicodeDecodeError, OverflowError) as e:
        raise RefusedPickle(f"{path}: not a complete pickle ({_short(e)})") from None
    global _budget
    _budget = _Budget()
    try:
        return _checked_tree(_Unpickler(io.BytesIO(data)).load())
    except RefusedPickle as e:
        raise RefusedPickle(f"{path}: {e}") from None
    except (EOFError, pickle.UnpicklingError, ValueError, TypeError, AttributeError,
            IndexError, KeyError, MemoryError, OverflowError, SystemError) as e:
        # SystemError: numpy's dtype.__setstate__ answers some malformed states with it.
        raise RefusedPickle(f"{path}: not a complete pickle ({type(e).__name__}: {e})") from None
