"""The safetensors layout with numpy: 8-byte little-endian header length, JSON header, raw data."""

import contextlib
import json
import os
import struct
import tempfile

import numpy as np

_NUMPY_DTYPES = {"F32": np.dtype("<f4"), "F16": np.dtype("<f2")}


def as_numpy(value):
    """numpy array from a numpy array, a torch tensor (any device, bf16 included) or a list."""
    if hasattr(value, "detach"):
        value = value.detach().cpu()
        if str(value.dtype) == "torch.bfloat16":
            value = value.float()
        value = value.numpy()
    return np.asarray(value)


def float32_to_bfloat16_bits(a):
    """Round-to-nearest-even bf16 bit patterns (uint16) of a float32 array."""
    bits = np.ascontiguousarray(a, dtype="<f4").view("<u4").astype(np.uint64)
    nan = np.isnan(a)
    rounded = ((bits + 0x7FFF + ((bits >> 16) & 1)) >> 16).astype("<u2")
    rounded[nan] = ((bits[nan] >> 16) | 0x40).astype("<u2")
    return rounded


def bfloat16_bits_to_float32(bits):
    return (bits.astype("<u4") << 16).view("<f4")


def encode_safetensors(tensors, metadata=None, dtypes=None, where="safetensors"):
    """The safetensors bytes of {name: array}. dtypes maps a name to "F32" (default), "F16" or
    "BF16"."""
    dtypes = dtypes or {}
    header = {}
    if metadata:
        header["__metadata__"] = {str(k): str(v) for k, v in metadata.items()}
    blobs = []
    offset = 0
    for name, value in tensors.items():
        array = as_numpy(value).astype(np.float32)
        dtype = dtypes.get(name, "F32")
        if dtype == "BF16":
            raw = float32_to_bfloat16_bits(array).tobytes()
        elif dtype in _NUMPY_DTYPES:
            raw = np.ascontiguousarray(array, dtype=_NUMPY_DTYPES[dtype]).tobytes()
        else:
            raise ValueError(f"{where}: tensor '{name}': dtype must be F32, F16 or BF16, not {dtype}")
        header[name] = {"dtype": dtype, "shape": list(array.shape),
                        "data_offsets": [offset, offset + len(raw)]}
        blobs.append(raw)
        offset += len(raw)
    text = json.dumps(header, separators=(",", ":")).encode("utf-8")
    text += b" " * ((8 - len(text) % 8) % 8)
    return b"".join([struct.pack("<Q", len(text)), text] + blobs)


def write_safetensors(path, tensors, metadata=None, dtypes=None):
    """Write {name: array} to `path` (atomically). dtypes as for encode_safetensors."""
    data = encode_safetensors(tensors, metadata, dtypes, where=path)
    with atomic_output(path, "wb") as f:
        f.write(data)


@contextlib.contextmanager
def atomic_output(path, mode):
    """A file that becomes `path` when the block ends without an error. It is created exclusively
    beside `path` (mkstemp: never a link someone planted) as .NAME.gwdebug-tmp-XXXXXX, as the C++
    side's write_file_atomically does, and removed if the block fails."""
    folder = os.path.dirname(os.path.abspath(path))
    fd, tmp = tempfile.mkstemp(dir=folder, prefix="." + os.path.basename(path) + ".gwdebug-tmp-")
    try:
        umask = os.umask(0)
        os.umask(umask)
        os.fchmod(fd, 0o666 & ~umask)
        with os.fdopen(fd, mode) as f:
            yield f
        os.replace(tmp, path)
    except BaseException:
        if os.path.lexists(tmp):
            os.unlink(tmp)
        raise


def read_safetensors(path):
    """Return ({name: float32 array}, metadata dict). Raises ValueError naming the problem."""
    with open(path, "rb") as f:
        return decode_safetensors(f.read(), path)


def decode_safetensors(data, where="safetensors"):
    """({name: float32 array}, metadata dict) of safetensors bytes; ValueError naming `where`."""
    if len(data) < 8:
        raise ValueError(f"{where}: header: file too short")
    (n,) = struct.unpack("<Q", data[:8])
    if n > len(data) - 8:
        raise ValueError(f"{where}: header: length {n} exceeds the file size")
    header = json.loads(data[8:8 + n])
    base = 8 + n
    metadata = header.pop("__metadata__", {})
    out = {}
    for name, entry in header.items():
        begin, end = entry["data_offsets"]
        if end > len(data) - base or begin > end:
            raise ValueError(f"{where}: tensor '{name}': data_offsets out of range")
        raw = data[base + begin:base + end]
        if entry["dtype"] == "BF16":
            array = bfloat16_bits_to_float32(np.frombuffer(raw, dtype="<u2"))
        elif entry["dtype"] in _NUMPY_DTYPES:
            array = np.frombuffer(raw, dtype=_NUMPY_DTYPES[entry["dtype"]]).astype(np.float32)
        else:
            raise ValueError(f"{where}: tensor '{name}': unsupported dtype {entry['dtype']}")
        out[name] = array.reshape(entry["shape"])
    return out, metadata
