"""Weight exchange: a model's state_dict as safetensors, the configuration in the metadata."""


import torch

from gwscene.safetensors_io import read_safetensors, write_safetensors

from .config import GraphWorldConfig
from .model import GraphWorldHead

WEIGHTS_FORMAT = "graphworld-head"
WEIGHTS_FORMAT_VERSION = "1"


def save_weights(model, path, extra_metadata=None):
    metadata = {"format": WEIGHTS_FORMAT, "format_version": WEIGHTS_FORMAT_VERSION,
                "config": model.cfg.to_json()}
    metadata.update({str(k): str(v) for k, v in (extra_metadata or {}).items()})
    tensors = {name: t.detach().float() for name, t in model.state_dict().items()}
    write_safetensors(path, tensors, metadata=metadata)


def load_weights(path):
    tensors, metadata = read_safetensors(path)
    if metadata.get("format") != WEIGHTS_FORMAT:
        raise ValueError(f"{path}: __metadata__.format: expected {WEIGHTS_FORMAT!r}")
    model = GraphWorldHead(GraphWorldConfig.from_json(metadata["config"]))
    model.load_state_dict({k: torch.from_numpy(v.copy()) for k, v in tensors.items()})
    return model.eval(), metadata
