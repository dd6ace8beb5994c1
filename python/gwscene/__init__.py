"""Read and write GraphWorld debugger scenes (NAME.gwscene.json + NAME.gwscene.safetensors).

Only numpy is required; torch tensors are accepted wherever arrays are. See docs/scene-format.md.
"""

from .safetensors_io import read_safetensors, write_safetensors
from .scene_writer import SceneWriter, FORMAT_VERSION
from .scene_reader import read_scene
from .recorder import SceneRecorder

__all__ = ["SceneWriter", "SceneRecorder", "FORMAT_VERSION", "read_scene", "read_safetensors",
           "write_safetensors"]
