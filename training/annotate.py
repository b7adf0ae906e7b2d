#!/usr/bin/python3 -s
"""Writes measured validation figures into a model's `metrics` (the `temporalik` metadata entry), from the eval.json
files that `temporalik eval` (C#, ONNX Runtime, tick by tick) wrote; the graph and the rest of the metadata are kept.

    temporalik eval MODEL ../shared/data/cmu-val -o eval/cmu-val
    temporalik eval MODEL ../shared/data/accad-val -o eval/accad-val
    /usr/bin/python3 -s training/annotate.py MODEL eval/cmu-val/eval.json eval/accad-val/eval.json

Each folder of each eval.json becomes one entry of `metrics` (the pooled `all` folder only when it is the only one),
with the figures of the `--estimator` row (default `model`, the network alone). The Pose Model Asset's inspector shows
them, and `PosePredictor.Metadata.Json` holds them."""

import argparse
import json
import sys

# The figures kept per folder: what the model card's tables show.
FIGURES = ("frames", "meanJointPositionErrorCm", "lowerBodyPositionErrorCm", "hipPositionErrorCm", "deviceDistanceCm",
           "meanEulerErrorDeg", "meanGeodesicErrorDeg", "jitter", "jitterTruth")


class AnnotateError(Exception):
    pass


def metrics_from(eval_paths, estimator="model"):
    """{folder: {figure: value}} from eval.json files, rounded to what the measurement resolves."""
    out = {}
    for path in eval_paths:
        try:
            with open(path) as f:
                report = json.load(f)
        except (OSError, json.JSONDecodeError) as e:
            raise AnnotateError(f"{path}: cannot read an eval.json ({e})")
        folders = report.get("folders")
        if not isinstance(folders, dict) or not folders:
            raise AnnotateError(f"{path}: no 'folders' object; expected the eval.json of `temporalik eval`")
        names = [n for n in folders if n != "all"] or list(folders)
        for name in names:
            rows = folders[name]
            if estimator not in rows:
                raise AnnotateError(f"{path}: folder '{name}' has no estimator '{estimator}' "
                                    f"(it has: {', '.join(rows)})")
            row = rows[estimator]
            missing = [k for k in FIGURES if k not in row]
            if missing:
                raise AnnotateError(f"{path}: folder '{name}', estimator '{estimator}' lacks {', '.join(missing)}")
            if name in out:
                raise AnnotateError(f"{path}: folder '{name}' is already given by an earlier eval.json")
            out[name] = {k: rounded(row[k]) for k in FIGURES}
    out["measuredWith"] = ("temporalik eval: ONNX Runtime, tick by tick with carried state from a fresh state per take, "
                           "inputs synthesised by FK, scored on the performer's skeleton; cm, degrees, m/s^3")
    return out


def rounded(value):
    if isinstance(value, dict):
        return {k: rounded(v) for k, v in value.items()}
    if isinstance(value, float):
        return round(value, 3)
    return value


def annotate(model_path, metrics, out_path=None):
    import onnx
    model = onnx.load(model_path)
    entry = next((p for p in model.metadata_props if p.key == "temporalik"), None)
    if entry is None:
        raise AnnotateError(f"{model_path}: no 'temporalik' metadata entry; is it a Temporal IK model?")
    meta = json.loads(entry.value)
    meta["metrics"] = metrics
    entry.value = json.dumps(meta, separators=(",", ":"))
    onnx.save(model, out_path or model_path)


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("model", help="the .onnx model to annotate (rewritten in place unless --out)")
    p.add_argument("evals", nargs="+", metavar="EVAL_JSON", help="eval.json files written by `temporalik eval`")
    p.add_argument("--estimator", default="model", help="which row of each eval to keep (default: model)")
    p.add_argument("--out", help="write the annotated model here instead")
    args = p.parse_args(sys.argv[1:] if argv is None else argv)
    try:
        metrics = metrics_from(args.evals, args.estimator)
        annotate(args.model, metrics, args.out)
    except AnnotateError as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    folders = [k for k in metrics if k != "measuredWith"]
    print(f"wrote the metrics of {', '.join(folders)} into {args.out or args.model}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
