"""Writes a copy of a weight file whose plan head's bias is 3e38: finite weights, but the decoded
plans overflow to infinity (the hardening tests check that this is an error, not a metric).
  write_overflowing_weights.py IN.safetensors OUT.safetensors"""

import os
import sys

import numpy as np

from gwscene.safetensors_io import read_safetensors, write_safetensors


def main(src, dst):
    tensors, metadata = read_safetensors(src)
    tensors["heads.plan.fc2.bias"] = np.full_like(tensors["heads.plan.fc2.bias"], 3e38)
    os.makedirs(os.path.dirname(os.path.abspath(dst)), exist_ok=True)
    write_safetensors(dst, tensors, metadata=metadata)


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
