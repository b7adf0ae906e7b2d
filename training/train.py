#!/usr/bin/python3 -s
"""Trains a Temporal IK model on data sets built by `temporalik dataset build` and exports it to ONNX.

    /usr/bin/python3 -s training/train.py --train DIR --val DIR [--val DIR2] --out DIR --config default
    /usr/bin/python3 -s training/train.py --smoke --train DIR --val DIR --out DIR   # seconds, for CI
    /usr/bin/python3 -s training/train.py --init MODEL.onnx --train DIR --val DIR --out DIR   # fine-tune MODEL
See training/README.md."""

import argparse
import os
import sys


def parse(argv):
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--train", action="append", required=True, metavar="DIR",
                   help="training data set folder (x.npy, y.npy, dataset.json); repeat to join several")
    p.add_argument("--val", action="append", default=[], metavar="DIR",
                   help="held-out data set folder, scored every epoch; repeat for several")
    p.add_argument("--select-on", metavar="NAME",
                   help="the validation set (folder name) whose whole-recording loss picks the best epoch and stops "
                        "early, or 'mean' for the mean over all sets (default: the set named like *mhad*, the "
                        "performers no training folder holds, when one is given; the mean otherwise)")
    p.add_argument("--out", required=True, metavar="DIR", help="run folder: log.csv, checkpoints, model.onnx")
    p.add_argument("--config", default="default", help="baseline (the report's), default, or smoke")
    p.add_argument("--smoke", action="store_true", help="same as --config smoke: a few seconds, for CI")
    p.add_argument("--minutes", type=float, help="training time budget (default: the config's)")
    p.add_argument("--epochs", type=int, help="maximum epochs (default: the config's)")
    p.add_argument("--patience", type=int, help="early stopping patience in epochs (default: the config's)")
    p.add_argument("--layers", type=int)
    p.add_argument("--hidden", type=int)
    p.add_argument("--window", type=int, help="frames per window that carry loss")
    p.add_argument("--burnin", type=int, help="frames run before the loss window, without loss")
    p.add_argument("--batch", type=int)
    p.add_argument("--lr", type=float)
    p.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                   help="override any config field (JSON value), "
                        "e.g. --set lr_schedule=cosine-time --set input_noise=0")
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--threads", type=int, default=int(os.environ.get("TEMPORALIK_THREADS", "1")),
                   help="torch threads per process (default 1; the machine is shared)")
    p.add_argument("--resume", action="store_true", help="continue from OUT/checkpoint-last.pt")
    p.add_argument("--init", metavar="MODEL",
                   help="fine-tune: start from this model (an .onnx exported by this package, or a checkpoint .pt) "
                        "with its layers, hidden size, feature layout and frozen normalisation; the learning rate is "
                        "the config's / 10 unless --lr is given")
    p.add_argument("--freeze-layers", type=int, default=0, metavar="N",
                   help="with --init: the first N LSTM layers keep the base model's weights")
    a = p.parse_args(argv)
    if a.freeze_layers and not a.init:
        p.error("--freeze-layers needs --init")
    if a.smoke:
        a.config = "smoke"
    return a


def main(argv=None):
    args = parse(sys.argv[1:] if argv is None else argv)
    from temporalik_train import threads
    threads.limit(args.threads)
    from temporalik_train.dataset import DataSetError
    from temporalik_train.init_from_model import ModelFileError
    from temporalik_train.trainer import train
    try:
        train(args)
    except (DataSetError, ModelFileError) as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
