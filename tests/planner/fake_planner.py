"""A scripted planner for the fault tests and the overhead benchmark: plans straight ahead at the
ego's speed, and misbehaves as --mode says."""

import argparse
import os
import sys
import time

import numpy as np

from gwscene.planner_server import serve
from gwscene.safetensors_io import encode_safetensors

MODES = ("ok", "slow", "crash", "exit-in-handshake", "hang-in-handshake", "wrong-shape", "nan", "truncated", "hang",
         "stdout-noise", "refuse", "bad-protocol", "crash-on-third",
         "huge")


def straight_plan(request, T):
    speed = float(np.hypot(*request.inputs["ego_hist"][-1, 4:6]))
    t = 0.5 * np.arange(1, T + 1)
    plan = np.zeros((2, T, 2), dtype=np.float32)
    plan[:, :, 0] = speed * t
    plan[1, :, 1] = 0.1 * t  # a second mode drifting left
    return plan


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--mode", choices=MODES, default="ok")
    ap.add_argument("--delay-ms", type=float, default=0)
    ap.add_argument("--gate", help="answer no request until this file exists (a test opens it)")
    args = ap.parse_args()
    T = 12
    if args.mode == "exit-in-handshake":
        print("fake planner: cannot load my weights", file=sys.stderr)
        sys.exit(3)
    if args.mode == "hang-in-handshake":  # loading weights forever
        time.sleep(3600)
    if args.mode == "bad-protocol":
        sys.stdout.buffer.write(encode_safetensors({}, {"gw.type": "hello", "gw.protocol": "99"}))
        sys.stdout.flush()
        sys.stdin.buffer.read()
        return
    calls = [0]

    def plan(request):
        calls[0] += 1
        while args.gate and not os.path.exists(args.gate):
            time.sleep(0.005)
        if args.delay_ms:
            time.sleep(args.delay_ms / 1000)
        mode = args.mode
        if mode == "crash" or (mode == "crash-on-third" and calls[0] == 3):
            print("fake planner: segmentation fault in my_model.forward", file=sys.stderr)
            sys.stderr.flush()
            os._exit(139)
        if mode == "hang":
            time.sleep(3600)
        if mode == "refuse":
            raise RuntimeError("CUDA out of memory (fake)")
        plan = straight_plan(request, T)
        if mode == "wrong-shape":
            return {"plan_traj": plan[:, :5]}
        if mode == "nan":
            plan[0, 3, 1] = np.nan
        if mode == "huge":
            plan[0, 2, 0] = 3e38
        if mode == "stdout-noise":
            sys.__stdout__.write("loading weights... done\n")  # outside the protocol
            sys.__stdout__.flush()
        if mode == "truncated":
            data = encode_safetensors({"plan_traj": plan}, {"gw.type": "plan", "gw.id": request.id})
            sys.__stdout__.buffer.write(data[: len(data) // 2])
            sys.__stdout__.flush()
            os._exit(0)
        return {"plan_traj": plan, "plan_prob": np.array([0.7, 0.3], dtype=np.float32)}

    serve(plan, name="fake-" + args.mode, version="1", settings=["K"],
          outputs=["plan_traj", "plan_prob"], horizon=T)


if __name__ == "__main__":
    main()
