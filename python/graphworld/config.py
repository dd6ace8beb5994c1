"""Architecture and inference settings; they travel in the weight file's metadata."""

import dataclasses
import json

STATE_DIM = 7          # x, y, cos(yaw), sin(yaw), vx, vy, valid — in the current ego frame
NUM_CLASSES = 11       # gw::AgentClass
NUM_MAP_TYPES = 5      # gw::MapElementType
NUM_COMMANDS = 3       # left, straight, right
# Fixed input/output scales (always applied as a float32 multiply by the inverse, so C++ rounds the
# same way): positions are fed as metres × (1 / POS_SCALE), velocities as
# (m/s) / VEL_SCALE, and decoded trajectories are TRAJ_SCALE × the head output (metres).
POS_SCALE = 20.0
VEL_SCALE = 10.0
TRAJ_SCALE = 10.0
SIZE_SCALE = 0.2       # box length and width, metres -> input units


@dataclasses.dataclass
class GraphWorldConfig:
    # architecture (fixed by the weights)
    C: int = 64             # feature width
    heads: int = 4          # attention heads
    M: int = 6              # motion modes per agent
    M_ego: int = 6          # ego planning modes
    T: int = 12             # future steps decoded
    L: int = 4              # history frames (current one included)
    map_points: int = 10    # points per map polyline after resampling
    # module ablations (fixed by the weights): without ECIG the ego queries attend to every agent
    # (no radius, no K); without WSCP the world state is not refined by the flow and alpha is 1
    ecig: bool = True
    wscp: bool = True
    # decoded trajectories are offsets from a constant-velocity extrapolation of the current state
    # (ego and agents) instead of from the current position; step_seconds is the future step
    velocity_prior: bool = False
    step_seconds: float = 0.5
    # inference settings (defaults; the debugger changes them without reloading)
    K: int = 8              # neighbours kept by PadOrTrim
    tau: float = 10.0       # neighbour radius, metres
    S: int = 2              # flow-matching solver steps
    solver: str = "euler"   # "euler" or "heun"
    strategy: str = "radius"  # "radius": within tau then nearest K; "nearest": nearest K regardless
    graph: str = "star"     # "star": ego <- neighbours; "full": neighbours also attend to each other

    def to_json(self):
        return json.dumps(dataclasses.asdict(self), sort_keys=True)

    @staticmethod
    def from_json(text):
        fields = {f.name for f in dataclasses.fields(GraphWorldConfig)}
        data = json.loads(text)
        unknown = set(data) - fields
        if unknown:
            raise ValueError(f"config: unknown fields {sorted(unknown)}")
        return GraphWorldConfig(**data)
