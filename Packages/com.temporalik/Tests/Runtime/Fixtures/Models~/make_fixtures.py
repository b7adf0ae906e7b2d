#!/usr/bin/env python3
"""Writes the small ONNX models the Inference tests load: one that follows the model contract
(Documentation~/model-format.md) and several that break it in one way each, so that every refusal of
ModelDescription is tested against a real file. Run once, from anywhere, and commit the .onnx files:

    /usr/bin/python3 -s Packages/com.temporalik/Tests/Runtime/Fixtures/Models~/make_fixtures.py [--layouts DIR]

The layouts come from paper.layout.json and head-aligned.layout.json beside this script: the objects the C#
feature sets' Describe() writes (FeatureSetFactory.Create(name).Describe().ToJson(false)); refresh them when a
layout changes. --layouts DIR reads them from DIR instead. Random weights with a fixed seed; the models are tiny
(hidden 8 or 4) so all fixtures stay far below 200 KB.

--bench-model PATH writes one report-sized model (2 x 64, the given layout) for benchmarks; not committed.
"""
import argparse
import io
import json
import os
import sys

import onnx
import torch

HERE = os.path.dirname(os.path.abspath(__file__))

JOINTS = ["Hips", "Spine", "Spine1", "Neck", "Head",
          "LeftShoulder", "LeftArm", "LeftForeArm", "LeftHand",
          "RightShoulder", "RightArm", "RightForeArm", "RightHand",
          "LeftUpLeg", "LeftLeg", "LeftFoot", "LeftToeBase",
          "RightUpLeg", "RightLeg", "RightFoot", "RightToeBase"]
PARENTS = [-1, 0, 1, 2, 3, 2, 5, 6, 7, 2, 9, 10, 11, 0, 13, 14, 15, 0, 17, 18, 19]
# A rough rest pose at body size 1: the Head is 1 above the toes (metres / standing head height).
REST = [[0, 0.56, 0], [0, 0.06, 0], [0, 0.12, 0], [0, 0.18, 0], [0, 0.08, 0],
        [-0.03, 0.12, 0], [-0.1, 0, 0], [-0.17, 0, 0], [-0.15, 0, 0],
        [0.03, 0.12, 0], [0.1, 0, 0], [0.17, 0, 0], [0.15, 0, 0],
        [-0.06, -0.03, 0], [0, -0.25, 0], [0, -0.25, 0], [0, -0.03, 0.08],
        [0.06, -0.03, 0], [0, -0.25, 0], [0, -0.25, 0], [0, -0.03, 0.08]]


def layout(name, folder=None):
    """The layout object the C# feature set's Describe() writes (kept beside this script as NAME.layout.json)."""
    with open(os.path.join(folder or HERE, name + ".layout.json")) as f:
        return json.load(f)


class Lstm(torch.nn.Module):
    """The contract's graph: normalisation baked in, LSTM with explicit state, a dense output layer."""

    def __init__(self, f_in, f_out, layers, hidden, normalise=True):
        super().__init__()
        self.normalise = normalise
        self.lstm = torch.nn.LSTM(f_in, hidden, layers, batch_first=True)
        self.dense = torch.nn.Linear(hidden, f_out)
        self.register_buffer("x_mean", torch.randn(f_in) * 0.1)
        self.register_buffer("x_std", torch.rand(f_in) + 0.5)
        self.register_buffer("y_mean", torch.randn(f_out) * 0.1)
        self.register_buffer("y_std", torch.rand(f_out) * 0.5 + 0.5)

    def forward(self, x, h0, c0):
        if not self.normalise:  # the refused fixtures: smaller without it, and it plays no part in their tests
            z, (hn, cn) = self.lstm(x, (h0, c0))
            return self.dense(z), hn, cn
        z, (hn, cn) = self.lstm((x - self.x_mean) / self.x_std, (h0, c0))
        return self.dense(z) * self.y_std + self.y_mean, hn, cn


def metadata(layout, layers, hidden, **overrides):
    meta = {
        "format": "temporalik-model",
        "formatVersion": 1,
        "frameRate": 50,
        "features": layout,
        "skeleton": {"joints": JOINTS, "parents": PARENTS, "restOffsets": REST, "bodySize": 1.6},
        "lstm": {"layers": layers, "hidden": hidden},
        "normalization": "baked",
        "training": {"data": "none (test fixture, random weights)", "command": "make_fixtures.py", "epochs": 0},
        "metrics": {},
        "license": "MIT",
    }
    meta.update(overrides)
    return meta


def export(path, layout, layers=2, hidden=8, f_in=None, f_out=None, names=("x", "h0", "c0", "y", "hn", "cn"),
           meta=None, raw_meta=None, seed=1, normalise=True):
    torch.manual_seed(seed)
    f_in = layout["inputSize"] if f_in is None else f_in
    f_out = layout["outputSize"] if f_out is None else f_out
    model = Lstm(f_in, f_out, layers, hidden, normalise).eval()
    x = torch.zeros(1, 3, f_in)
    h = torch.zeros(layers, 1, hidden)
    buf = io.BytesIO()
    torch.onnx.export(model, (x, h, h.clone()), buf, opset_version=14,
                      input_names=list(names[:3]), output_names=list(names[3:]),
                      dynamic_axes={names[0]: {0: "batch", 1: "seq"}, names[1]: {1: "batch"}, names[2]: {1: "batch"},
                                    names[3]: {0: "batch", 1: "seq"}, names[4]: {1: "batch"}, names[5]: {1: "batch"}})
    proto = onnx.load_from_string(buf.getvalue())
    value = raw_meta if raw_meta is not None else json.dumps(
        meta if meta is not None else metadata(layout, layers, hidden), separators=(",", ":"))
    if value is not False:
        proto.metadata_props.add(key="temporalik", value=value)
    proto.producer_name = "temporalik make_fixtures.py"
    onnx.checker.check_model(proto)
    with open(path, "wb") as f:
        f.write(proto.SerializeToString())
    print(f"{os.path.relpath(path)}: {os.path.getsize(path)} bytes")


def write_reference(onnx_path, layout, layers, hidden, seed, frames=6):
    """PyTorch's outputs for a known input, so a test checks that C# stepping gives the same numbers."""
    torch.manual_seed(seed)
    model = Lstm(layout["inputSize"], layout["outputSize"], layers, hidden).eval()
    t = torch.arange(frames, dtype=torch.float32)[:, None]
    i = torch.arange(layout["inputSize"], dtype=torch.float32)[None, :]
    x = torch.sin(0.37 * t + 0.11 * i)[None]
    h = torch.zeros(layers, 1, hidden)
    with torch.no_grad():
        y, _, _ = model(x, h, h.clone())
    path = os.path.splitext(onnx_path)[0] + ".reference.txt"
    with open(path, "w") as f:
        f.write("# y of %s for x[t, i] = sin(0.37 t + 0.11 i), t = 0..%d, from a zero state; one frame per line\n"
                % (os.path.basename(onnx_path), frames - 1))
        for row in y[0]:
            f.write(" ".join("%.8g" % float(v) for v in row) + "\n")
    print(f"{os.path.relpath(path)}: {os.path.getsize(path)} bytes")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--layouts", help="folder with paper.layout.json and head-aligned.layout.json (default: beside this script)")
    ap.add_argument("--bench-model", help="write a report-sized 2x64 head-aligned model here and stop")
    args = ap.parse_args()
    paper, aligned = layout("paper", args.layouts), layout("head-aligned", args.layouts)
    if args.bench_model:
        export(args.bench_model, aligned, layers=2, hidden=64)
        return

    def out(name):
        return os.path.join(HERE, name)

    # Valid models.
    export(out("paper-2x8.onnx"), paper, layers=2, hidden=8)
    write_reference(out("paper-2x8.onnx"), paper, layers=2, hidden=8, seed=1)
    export(out("head-aligned-2x8.onnx"), aligned, layers=2, hidden=8, seed=2)
    # One contract violation each (tiny: 1 layer of 4).
    small = dict(layers=1, hidden=4, normalise=False)
    export(out("bad-no-metadata.onnx"), paper, raw_meta=False, **small)
    export(out("bad-json.onnx"), paper, raw_meta="{\"format\": \"temporalik-model\", ", **small)
    export(out("bad-format.onnx"), paper, meta=metadata(paper, 1, 4, format="someone-elses-model"), **small)
    export(out("bad-version.onnx"), paper, meta=metadata(paper, 1, 4, formatVersion=99), **small)
    unknown = dict(paper, name="quaternion-soup")
    export(out("bad-feature-name.onnx"), paper, meta=metadata(unknown, 1, 4), **small)
    export(out("bad-input-size.onnx"), aligned, f_in=27, meta=metadata(aligned, 1, 4), **small)
    export(out("bad-output-size.onnx"), paper, f_out=128, meta=metadata(paper, 1, 4), **small)
    export(out("bad-hidden.onnx"), paper, meta=metadata(paper, 1, 16), **small)
    export(out("bad-names.onnx"), paper, names=("input", "h", "c", "output", "h_out", "c_out"), **small)
    export(out("bad-layout-version.onnx"), paper, meta=metadata(dict(paper, version=7), 1, 4), **small)
    export(out("bad-normalization.onnx"), paper, meta=metadata(paper, 1, 4, normalization="runtime"), **small)
    broken_skeleton = metadata(paper, 1, 4)
    broken_skeleton["skeleton"] = dict(broken_skeleton["skeleton"], parents=PARENTS[:-1])
    export(out("bad-skeleton.onnx"), paper, meta=broken_skeleton, **small)
    return 0


if __name__ == "__main__":
    sys.exit(main())
