#!/usr/bin/python3 -s
"""Exports a Temporal IK model to ONNX (train.py already does this at the end of a run).

    /usr/bin/python3 -s training/export_onnx.py --checkpoint RUN/checkpoint-best.pt --out model.onnx
    /usr/bin/python3 -s training/export_onnx.py --untrained --layout DIR/dataset.json --out model.onnx
The second writes a randomly initialised model (identity normalisation) of the right shape, for tests.
--int8 also writes <stem>.int8.onnx beside the model: its LSTM weights in int8 (training/quantize.py)."""

import argparse
import os
import shlex
import sys


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--out", required=True, help="the .onnx file to write (and <stem>.reference.json beside it)")
    p.add_argument("--checkpoint", help="a checkpoint written by train.py")
    p.add_argument("--untrained", action="store_true", help="random weights, identity normalisation")
    p.add_argument("--layout", help="with --untrained: dataset.json (or its folder) giving layout and skeleton")
    p.add_argument("--layers", type=int, default=2)
    p.add_argument("--hidden", type=int, default=64)
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--int8", action="store_true", help="also write <stem>.int8.onnx, quantised by training/quantize.py")
    args = p.parse_args(sys.argv[1:] if argv is None else argv)
    if bool(args.checkpoint) == bool(args.untrained):
        p.error("give either --checkpoint or --untrained")
    if args.untrained and not args.layout:
        p.error("--untrained needs --layout")

    from temporalik_train import threads
    threads.limit(1)
    import numpy as np
    import torch
    from temporalik_train.dataset import load_layout
    from temporalik_train.init_from_model import sources_of
    from temporalik_train.model_format import export_model
    from temporalik_train.model import TemporalIKNet

    if args.untrained:
        torch.manual_seed(args.seed)
        d = load_layout(args.layout)
        layout = {k: d[k] for k in ("frameRate", "features", "skeleton", "inputSize", "outputSize")}
        net = TemporalIKNet(d["inputSize"], d["outputSize"], args.layers, args.hidden)
        training = {"untrained": True, "command": " ".join(shlex.quote(a) for a in sys.argv), "seed": args.seed,
                    "torch": torch.__version__, "parameters": net.parameter_count()}
        sources = {f"{s.get('source', '')} {s.get('rig', '')}".lower() for s in d.get("sequences", [])}
        rows = np.random.default_rng(args.seed).normal(size=(64, d["inputSize"])).astype(np.float32)
    else:
        state = torch.load(args.checkpoint)
        h = state["hyper"]
        net = TemporalIKNet(h["input_size"], h["output_size"], h["layers"], h["hidden"])
        net.load_state_dict(state["model"])
        layout = state["layout"]
        training = state.get("training") or {"epochs": state["epoch"], "seconds": state["seconds"],
                                             "config": state["config"], "partial": True}
        if state.get("fineTunedFrom") and "fineTunedFrom" not in training:
            training["fineTunedFrom"] = state["fineTunedFrom"]
        sources = sources_of(training)   # a fine-tuned model's base's libraries
        for part in training.get("data", {}).get("train", []):
            path = os.path.join(part["path"], "dataset.json")
            if os.path.isfile(path):
                sources |= {f"{s.get('source', '')} {s.get('rig', '')}".lower()
                            for s in load_layout(path).get("sequences", [])}
        rows = (net.x_mean + torch.randn(64, net.input_size) / net.x_inv_std).numpy()
    info = export_model(net, layout, training, sources, args.out, reference_x=rows)
    print(f"wrote {info['path']} ({info['bytes']} bytes, {net.parameter_count()} parameters) "
          f"and {info['reference']}")
    if args.int8:
        from temporalik_train.quantization import quantize_file
        q = quantize_file(args.out, os.path.splitext(args.out)[0] + ".int8.onnx")
        print(f"wrote {q['path']} ({q['bytes']} bytes, int8 LSTM weights)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
