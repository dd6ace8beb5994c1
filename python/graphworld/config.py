"""Architecture and inference settings; they travel in the weight file's metadata.

Architecture fields and the shared constants are declared once, in model_schema.json beside this
file; the inference defaults are the settings gwscene/settings_schema.json marks "weights". The C++
side compiles the same files (gw/model/model_schema.hpp, gw/settings/settings_schema.hpp).
"""

import dataclasses
import json
import numbers
import pathlib

from gwscene.settings import weights_fields

SCHEMA_PATH = pathlib.Path(__file__).with_name("model_schema.json")
SCHEMA = json.loads(SCHEMA_PATH.read_text())
_CONSTANTS = {c["name"]: c["value"] for c in SCHEMA["constants"]}

STATE_DIM = _CONSTANTS["STATE_DIM"]          # x, y, cos(yaw), sin(yaw), vx, vy, valid (ego frame)
NUM_CLASSES = _CONSTANTS["NUM_CLASSES"]      # gw::AgentClass
NUM_MAP_TYPES = _CONSTANTS["NUM_MAP_TYPES"]  # gw::MapElementType
NUM_COMMANDS = _CONSTANTS["NUM_COMMANDS"]    # left, straight, right
NUM_SIGNAL_STATES = _CONSTANTS["NUM_SIGNAL_STATES"]  # gw::SignalState
# Fixed input/output scales (always applied as a float32 multiply by the inverse, so C++ rounds the
# same way): positions are fed as metres × (1 / POS_SCALE), velocities as
# (m/s) / VEL_SCALE, and decoded trajectories are TRAJ_SCALE × the head output (metres).
POS_SCALE = float(_CONSTANTS["POS_SCALE"])
VEL_SCALE = float(_CONSTANTS["VEL_SCALE"])
TRAJ_SCALE = float(_CONSTANTS["TRAJ_SCALE"])
SIZE_SCALE = float(_CONSTANTS["SIZE_SCALE"])  # box length and width, metres -> input units
TURN_COMMAND_THRESHOLD = float(_CONSTANTS["TURN_COMMAND_THRESHOLD"])  # rad

_TYPES = {"int": int, "float": float, "bool": bool, "enum": str}
FIELDS = SCHEMA["config"] + weights_fields()


def _check(field, value):
    """The value of one config field as the schema allows it, or ValueError naming the field."""
    name, kind = field["name"], field["type"]
    is_bool = type(value).__name__ in ("bool", "bool_")
    if kind == "float" and isinstance(value, numbers.Real) and not is_bool:
        value = float(value)
    elif kind == "int" and isinstance(value, numbers.Integral) and not is_bool:
        value = int(value)
    elif kind == "bool" and is_bool:
        value = bool(value)
    if type(value) is not _TYPES[kind]:
        raise ValueError(f"config: {name}: expected {kind}, found {value!r}")
    if kind in ("int", "float") and not field["min"] <= value <= field["max"]:
        raise ValueError(f"config: {name}: expected a value in [{field['min']}, {field['max']}], "
                         f"found {value!r}")
    if kind == "enum" and value not in field["values"]:
        raise ValueError(f"config: {name}: expected one of {field['values']}, found {value!r}")
    return value


def _post_init(self):
    for field in FIELDS:
        setattr(self, field["name"], _check(field, getattr(self, field["name"])))


def _to_json(self):
    return json.dumps(dataclasses.asdict(self), sort_keys=True)


def _from_json(text):
    data = json.loads(text)
    unknown = set(data) - {f["name"] for f in FIELDS}
    if unknown:
        raise ValueError(f"config: unknown fields {sorted(unknown)}")
    return GraphWorldConfig(**data)


# Architecture fields are fixed by the weights; inference ones are defaults the debugger changes
# without reloading (see model_schema.json for what each means).
GraphWorldConfig = dataclasses.make_dataclass(
    "GraphWorldConfig",
    [(f["name"], _TYPES[f["type"]], dataclasses.field(default=f["default"])) for f in FIELDS],
    namespace={"__post_init__": _post_init, "to_json": _to_json,
               "from_json": staticmethod(_from_json),
               "__doc__": "The head's config: " + ", ".join(f["name"] for f in FIELDS)},
)
GraphWorldConfig.__module__ = __name__
