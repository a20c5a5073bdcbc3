#!/usr/bin/python3
"""An example robot driver for fvp-step, with the simulator as the robot.

A real driver does the same with the arm: call fvp-step; while next.yaml says `move`, execute
its trajectory, capture, write the frame (images and pose) into the capture folder, and call
fvp-step again. Here the simulated robot is at the end of the trajectory at once and
fvp-sim-capture renders the frame there, as fvp-run's camera would.
  scripts/step-driver.py SCENE CAPTURE [--steps 5] [--seed 0] [--scale 1] [--tools DIR]
                         [-- fvp-step options...]
The first frame is the operator's placement: 0.35 m in front of the target cluster.
"""
import argparse
import os
import subprocess
import sys

import yaml


def run(*command):
    subprocess.run([str(c) for c in command], check=True)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("scene")
    parser.add_argument("capture")
    parser.add_argument("--steps", type=int, default=5, help="moves to make at most")
    parser.add_argument("--seed", type=int, default=0, help="fvp-run --seed to render as")
    parser.add_argument("--scale", default="1", help="image scale (fvp-sim-capture --scale)")
    parser.add_argument("--tools", default="build/release/tools")
    argv = sys.argv[1:]
    split = argv.index("--") if "--" in argv else len(argv)
    args = parser.parse_args(argv[:split])
    options = argv[split + 1:]  # passed to fvp-step
    tool = lambda name: os.path.join(args.tools, name)
    render = ["--scene", args.scene, "--session-seed", args.seed, "--scale", args.scale,
              "-o", args.capture]
    base = os.path.join(args.capture, "robot_base.yaml")
    os.makedirs(args.capture, exist_ok=True)
    run(tool("fvp-sim-capture"), *render, "--frontal", "0.35", "--robot-base", base)
    for step in range(args.steps + 1):
        run(tool("fvp-step"), args.capture, "--base", base, "--seed", args.seed, *options)
        with open(os.path.join(args.capture, "next.yaml")) as f:
            next_move = yaml.safe_load(f)
        if next_move["status"] != "move":
            print(f"step-driver: done after {step} moves ({next_move['reason']})")
            return
        if step == args.steps:
            break
        trajectory = next_move["trajectory"]
        print(f"step-driver: move {step + 1}: {len(trajectory)} trajectory points, "
              f"{trajectory[-1]['time_from_start']:.1f} s")
        poses = os.path.join(args.capture, "next-pose.yaml")
        with open(poses, "w") as f:
            yaml.safe_dump({"poses": [next_move["pose"]]}, f)
        run(tool("fvp-sim-capture"), *render, "--poses", poses, "--first-frame", next_move["frame"])
        os.remove(poses)
    print(f"step-driver: stopped after {args.steps} moves")


if __name__ == "__main__":
    sys.exit(main())
