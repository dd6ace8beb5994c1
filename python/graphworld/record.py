"""Record the PyTorch reference's outputs into a copy of a scene, as a user records their own
planner in an evaluation loop (docs/own-planner.md). The debugger then shows the recording
without a model, and its picture equals the C++ head's replan with the same weights
(tests/planner/recorded_equals_replanned.sh).

    python -m graphworld.record --weights W SCENE.gwscene.json -o OUT.gwscene.json
"""

import argparse
import sys

import torch

from gwscene import SceneRecorder

from .export import load_weights
from .features import frame_inputs


def main(argv=None):
    ap = argparse.ArgumentParser(prog="python -m graphworld.record", description=__doc__)
    ap.add_argument("scene")
    ap.add_argument("--weights", required=True)
    ap.add_argument("-o", "--out", required=True, help="the recorded scene, NAME.gwscene.json")
    ap.add_argument("--k", type=int, help="K (default: the weights')")
    ap.add_argument("--tau", type=float, help="tau, metres (default: the weights')")
    ap.add_argument("--strategy", choices=["radius", "nearest"], help="neighbour strategy")
    args = ap.parse_args(argv)
    torch.set_num_threads(1)
    model, _ = load_weights(args.weights)
    for key, value in (("K", args.k), ("tau", args.tau), ("strategy", args.strategy)):
        if value is not None:
            setattr(model.cfg, key, value)
    rec = SceneRecorder(args.scene)
    with torch.no_grad():
        for k in range(rec.frame_count):
            x = {n: torch.from_numpy(v) for n, v in frame_inputs(rec.scene, k, model.cfg).items()}
            out = model(x)
            rec.log_frame(k, plan=out["plan_traj"][0], plan_confidence=out["plan_prob"][0],
                          neighbours=out["nbr_idx"][0], attention_heads=out["ecig_attn"][0],
                          alpha=out["alpha"][0], motions=out["motion_traj"][0],
                          motion_confidence=out["motion_prob"][0],
                          world_state=out["w_steps"][0])
    rec.write(args.out)
    print(f"recorded {rec.frame_count} frames of {args.scene} into {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
