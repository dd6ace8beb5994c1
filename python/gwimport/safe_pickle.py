"""Loading pickles that should hold plain data only.

Unpickling calls whatever importable callable the file names, so a pickle from elsewhere can run
code. The loader here resolves only the names a ScenarioNet scenario needs (numpy arrays, dtypes
and scalars, defaultdict) and refuses every other one before it is imported.
"""

import collections
import pickle

import numpy as np

ALLOWED = {
    ("numpy.core.multiarray", "_reconstruct"),
    ("numpy._core.multiarray", "_reconstruct"),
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

_RESOLVED = {
    "_reconstruct": np.core.multiarray._reconstruct,
    "scalar": np.core.multiarray.scalar,
    "ndarray": np.ndarray,
    "dtype": np.dtype,
    "defaultdict": collections.defaultdict,
    "OrderedDict": collections.OrderedDict,
    "int": int, "float": float, "str": str, "list": list, "dict": dict, "set": set,
    "tuple": tuple, "bool": bool,
}


class RefusedPickle(ValueError):
    """The file is not a plain-data pickle (or not a complete one)."""


class _Unpickler(pickle.Unpickler):
    def find_class(self, module, name):
        if (module, name) not in ALLOWED:
            raise RefusedPickle(f"pickle names {module}.{name}, which a scenario does not need; "
                                f"refusing to load it (only numpy arrays and containers are allowed)")
        return _RESOLVED[name]


def load(path):
    """The object in the pickle file at path; RefusedPickle (with the path) on anything else."""
    with open(path, "rb") as f:
        try:
            return _Unpickler(f).load()
        except RefusedPickle as e:
            raise RefusedPickle(f"{path}: {e}") from None
        except (EOFError, pickle.UnpicklingError, ValueError, TypeError, AttributeError,
                IndexError, KeyError, MemoryError) as e:
            raise RefusedPickle(f"{path}: not a complete pickle ({type(e).__name__}: {e})") from None
