"""Load a scene's JSON part and, when present, its tensors (as float32 numpy arrays)."""

import json
import os

from .safetensors_io import read_safetensors


def read_scene(json_path):
    """Return (scene dict, {tensor name: array}). The C++ loader is the validating reader;
    this one checks only what it needs to read the file."""
    with open(json_path) as f:
        scene = json.load(f)
    if scene.get("format") != "gwscene":
        raise ValueError(f"{json_path}: format: expected \"gwscene\"")
    if scene.get("version") not in (1, 2):
        raise ValueError(f"{json_path}: version: unsupported version {scene.get('version')}")
    tensors = {}
    if scene.get("tensors"):
        tensors, _ = read_safetensors(os.path.join(os.path.dirname(json_path), scene["tensors"]))
    return scene, tensors
