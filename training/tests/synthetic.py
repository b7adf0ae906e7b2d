#!/usr/bin/python3 -s
"""Writes a synthetic data set in the exact format of `temporalik dataset build` (x.npy, y.npy, dataset.json).

A test fixture for the trainer only: the numbers are a smooth random process with memory, not motion, and
nothing trained on them is ever shipped.

    /usr/bin/python3 -s training/tests/synthetic.py OUT_DIR [--frames 20000] [--layout head-aligned|paper] [--seed 0]
"""

import argparse
import json
import os

import numpy as np

JOINTS = ["Hips", "Spine", "Spine1", "Neck", "Head",
          "LeftShoulder", "LeftArm", "LeftForeArm", "LeftHand",
          "RightShoulder", "RightArm", "RightForeArm", "RightHand",
          "LeftUpLeg", "LeftLeg", "LeftFoot", "LeftToeBase",
          "RightUpLeg", "RightLeg", "RightFoot", "RightToeBase"]
PARENTS = [-1, 0, 1, 2, 3, 2, 5, 6, 7, 2, 9, 10, 11, 0, 13, 14, 15, 0, 17, 18, 19]


def entries(spec):
    out, offset = [], 0
    for name, size, kind in spec:
        out.append({"name": name, "offset": offset, "size": size, "kind": kind})
        offset += size
    return out, offset


def layout(name):
    if name == "head-aligned":
        inputs = [("head.height", 1, "height"), ("head.rotation", 6, "rotation6d"), ("head.velocity", 3, "velocity")]
        for side in ("leftHand", "rightHand"):
            inputs += [(f"{side}.position", 3, "position"), (f"{side}.rotation", 6, "rotation6d"),
                       (f"{side}.velocity", 3, "velocity")]
        inputs += [("heading.yawRate", 1, "yawRate")]
        outputs = [("Hips.position", 3, "position")] + [(f"{j}.rotation", 6, "rotation6d") for j in JOINTS]
        world = []
    elif name == "paper":
        inputs = []
        for d in ("head", "leftHand", "rightHand"):
            inputs += [(f"{d}.position", 3, "position"), (f"{d}.rotation", 6, "sincos")]
        outputs = [("Hips.position", 3, "position")] + [(f"{j}.rotation", 6, "sincos") for j in JOINTS]
        world = {"input": [[0, 2], [9, 11], [18, 20]], "output": [[0, 2]]}
    else:
        raise ValueError(name)
    i, fi = entries(inputs)
    o, fo = entries(outputs)
    return {"name": name, "input": i, "output": o, "worldXZ": world}, fi, fo


def generate(out, frames=20000, layout_name="head-aligned", seed=0, frame_rate=50.0):
    g = np.random.default_rng(seed)
    features, fi, fo = layout(layout_name)
    latent = 8
    m = np.random.default_rng(1234)  # one mapping for every seed, so a validation set shares the training task
    a = m.normal(size=(latent, fo)) / np.sqrt(latent)
    b = m.normal(size=(latent, fi)) / np.sqrt(latent)
    c = m.normal(size=(latent, fi)) / np.sqrt(latent)
    xs, ys, seqs, start = [], [], [], 0
    while start < frames:
        n = int(min(frames - start, g.integers(80, 600)))
        t = np.arange(n + 10)[:, None] / frame_rate
        freq = g.uniform(0.2, 2.0, size=(1, latent))
        phase = g.uniform(0, 2 * np.pi, size=(1, latent))
        z = np.sin(2 * np.pi * freq * t + phase) + 0.1 * np.cumsum(g.normal(size=t.shape[:1] + (latent,)), 0) / 10
        y = np.tanh(z[10:] @ a)
        x = z[10:] @ b + 0.5 * (z[:-10] @ c) + 0.01 * g.normal(size=(n, fi))  # the past matters: memory helps
        if layout_name == "paper":
            walk = np.cumsum(g.normal(scale=0.01, size=(n, 2)), 0) + g.uniform(-3, 3, size=(1, 2))
            for xi, zi in features["worldXZ"]["input"]:
                x[:, xi] += walk[:, 0]
                x[:, zi] += walk[:, 1]
            for xo, zo in features["worldXZ"]["output"]:
                y[:, xo] += walk[:, 0]
                y[:, zo] += walk[:, 1]
        xs.append(x.astype(np.float32))
        ys.append(y.astype(np.float32))
        seqs.append({"source": f"synthetic/{len(seqs):03d}.bvh", "rig": "synthetic", "start": start, "length": n,
                     "bodySize": 1.0, "mirrored": False, "yawDegrees": 0.0, "scale": 1.0})
        start += n
    os.makedirs(out, exist_ok=True)
    np.save(os.path.join(out, "x.npy"), np.concatenate(xs))
    np.save(os.path.join(out, "y.npy"), np.concatenate(ys))
    rest = [[0.0, 0.0, 0.0]] + [list(map(float, g.normal(scale=0.1, size=3))) for _ in JOINTS[1:]]
    description = {
        "formatVersion": 1, "frameRate": frame_rate, "inputSize": fi, "outputSize": fo,
        "features": features,
        "skeleton": {"joints": JOINTS, "parents": PARENTS, "restOffsets": rest, "bodySize": 1.0},
        "sequences": seqs,
        "files": {"x": "x.npy", "y": "y.npy"},
        "issues": [],
    }
    with open(os.path.join(out, "dataset.json"), "w") as f:
        json.dump(description, f, indent=1)
    return description


if __name__ == "__main__":
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("out")
    p.add_argument("--frames", type=int, default=20000)
    p.add_argument("--layout", default="head-aligned", choices=["head-aligned", "paper"])
    p.add_argument("--seed", type=int, default=0)
    a = p.parse_args()
    generate(a.out, a.frames, a.layout, a.seed)
