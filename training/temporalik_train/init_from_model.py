"""Fine-tuning's starting point (`train.py --init MODEL`): a model this package exported (.onnx) or a training run's
checkpoint (.pt), read back into the network with its weights, its feature layout and its normalisation.

Fine-tuning keeps the base model's shape, layout and normalisation (the statistics are not recomputed on the new data),
so the fine-tuned model is a drop-in replacement: same inputs, same outputs, same meaning of every column.

How an exported graph holds the network (torch 1.13's exporter, opset 17; model_format.export_model writes it):
- `x` -> Sub(x_mean) -> Mul(x_inv_std): the input normalisation, two initializers of [F_in];
- one ONNX `LSTM` node per layer, in graph order: W [1, 4h, in], R [1, 4h, h], B [1, 8h] (the input then the
  recurrent bias), gates in ONNX's order i, o, f, c where torch's weight_ih_l{k} / weight_hh_l{k} / bias_*_l{k} hold
  i, f, g, o (g is ONNX's c);
- MatMul([hidden, F_out], the dense weight transposed) -> Add(dense bias);
- Mul(y_std) -> Add(y_mean) -> `y`: the output normalisation undone, two initializers of [F_out]."""

import dataclasses
import hashlib
import json
import math
import os

import numpy as np
import onnx
import torch
from onnx import numpy_helper

from . import configs
from .dataset import DataSetError
from .model import TemporalIKNet
from .model_format import LIBRARIES

# Rows of torch's gate blocks (i, f, g, o) taken from ONNX's blocks (i, o, f, c).
TORCH_GATES_FROM_ONNX = (0, 2, 3, 1)
METADATA_KEY = "temporalik"


class ModelFileError(Exception):
    """A base model that cannot be fine-tuned, with the file and what was expected."""


def sha256_of(path):
    digest = hashlib.sha256()
    with open(path, "rb") as f:
        for block in iter(lambda: f.read(1 << 20), b""):
            digest.update(block)
    return digest.hexdigest()


def package_version(path):
    """The Unity package's version when the model file lies inside the package (a shipped model), else None."""
    folder = os.path.dirname(os.path.abspath(path))
    for _ in range(4):
        manifest = os.path.join(folder, "package.json")
        if os.path.isfile(manifest):
            try:
                with open(manifest, encoding="utf-8") as f:
                    package = json.load(f)
            except (OSError, json.JSONDecodeError):
                return None
            return package.get("version") if package.get("name") == "com.temporalik" else None
        folder = os.path.dirname(folder)
    return None


def first_difference(model, data, where):
    """(field path, model's value, data's value) of the first place two JSON values differ, or None. Numbers are
    equal within float32 rounding; an object's keys are visited in the model's order, then the data's extra ones."""
    if isinstance(model, dict) and isinstance(data, dict):
        for key in list(model) + [k for k in data if k not in model]:
            if key not in data:
                return f"{where}.{key}", model[key], "(absent)"
            if key not in model:
                return f"{where}.{key}", "(absent)", data[key]
            found = first_difference(model[key], data[key], f"{where}.{key}")
            if found:
                return found
        return None
    if isinstance(model, list) and isinstance(data, list):
        for i in range(max(len(model), len(data))):
            if i >= len(model) or i >= len(data):
                return (f"{where}[{i}]", model[i] if i < len(model) else "(absent)",
                        data[i] if i < len(data) else "(absent)")
            found = first_difference(model[i], data[i], f"{where}[{i}]")
            if found:
                return found
        return None
    numbers = (int, float)
    if (isinstance(model, numbers) and isinstance(data, numbers)
            and not isinstance(model, bool) and not isinstance(data, bool)):
        same = math.isclose(model, data, rel_tol=1e-6, abs_tol=1e-9)
    else:
        same = model == data
    return None if same else (where, model, data)


def _short(value):
    text = value if isinstance(value, str) else json.dumps(value)
    return text if len(text) <= 80 else text[:77] + "..."


@dataclasses.dataclass
class BaseModel:
    """A model read back for fine-tuning: its network's state (TemporalIKNet's state_dict, normalisation included),
    shape, layout (`frameRate`, `features`, `skeleton`) and where it came from."""
    path: str
    kind: str                 # "onnx" or "checkpoint"
    state: dict
    layers: int
    hidden: int
    input_size: int
    output_size: int
    layout: dict
    training: dict            # the base model's own `training` record (empty when it has none)
    sources: set              # library ids the base model's weights were trained on, for the licence text
    sha256: str
    bytes: int

    # --- the command line ---

    def configure(self, cfg, args):
        """The fine-tuning config: the base model's layers and hidden size (an explicit `--layers`, `--hidden` or
        `--set` that contradicts them is refused; the named config's own values give way), and a tenth of the
        config's learning rate unless `--lr` or `--set lr=` gives one."""
        given = configs.parse_overrides(getattr(args, "set", []) or [])
        for field, option in (("layers", "--layers"), ("hidden", "--hidden")):
            value = getattr(args, field, None)
            value = value if value is not None else given.get(field)
            if value is not None and int(value) != getattr(self, field):
                raise SystemExit(f"{option} {value} contradicts --init {self.path}: the base model is a "
                                 f"{self.layers} x {self.hidden} LSTM, and fine-tuning keeps its shape (leave "
                                 f"{option} out, or train a new model without --init)")
        freeze = getattr(args, "freeze_layers", None) or 0
        if not 0 <= freeze <= self.layers:
            raise SystemExit(f"--freeze-layers {freeze}: the base model has {self.layers} LSTM layers "
                             f"(0 to {self.layers} can be frozen)")
        changes = {"layers": self.layers, "hidden": self.hidden}
        if getattr(args, "lr", None) is None and "lr" not in given:
            changes["lr"] = cfg.lr / 10.0
        lr = changes.get("lr", cfg.lr)
        if cfg.min_lr > lr and "min_lr" not in given:
            changes["min_lr"] = lr   # an annealed rate never rises above where it starts
        return dataclasses.replace(cfg, **changes)

    def check_layout(self, dataset):
        """Refuses a training set whose frame rate, feature layout or skeleton joints differ from the base model's,
        naming the first field that differs. The skeleton's rest offsets and body size may differ: a data set's are
        the mean of its bodies, and the fine-tuned model keeps the base model's (`layout_for`)."""
        mine = {"frameRate": self.layout.get("frameRate"), "features": self.layout.get("features"),
                "skeleton": {k: self.layout.get("skeleton", {}).get(k) for k in ("joints", "parents")}}
        data = {"frameRate": dataset.frame_rate, "features": dataset.features,
                "skeleton": {k: dataset.skeleton.get(k) for k in ("joints", "parents")}}
        for key in mine:
            found = first_difference(mine[key], data[key], key)
            if found:
                field, model_value, data_value = found
                raise DataSetError(
                    f"{dataset.json_path}: its layout differs from the base model's ({self.path}) at {field}: "
                    f"the model has {_short(model_value)}, the data set {_short(data_value)}. Fine-tuning keeps the model's "
                    "layout; build the data set with the features the model was trained on")

    def layout_for(self, data_layout):
        """What the fine-tuned model's metadata copies: the data's layout (checked equal) with the base model's
        reference skeleton, so the runtime poses the outputs on the skeleton it did before."""
        return dict(data_layout, skeleton=self.layout["skeleton"])

    # --- the network ---

    def network(self, dropout=0.0, freeze_layers=0):
        """A TemporalIKNet holding the base model's weights and normalisation; the first `freeze_layers` LSTM
        layers do not train."""
        net = TemporalIKNet(self.input_size, self.output_size, self.layers, self.hidden, dropout)
        net.load_state_dict(self.state)
        for k in range(freeze_layers):
            for name in ("weight_ih", "weight_hh", "bias_ih", "bias_hh"):
                getattr(net.core.lstm, f"{name}_l{k}").requires_grad_(False)
        return net

    def normalisation(self):
        """(x_mean, x_std, y_mean, y_std) as `dataset.normalisation` gives them: the base model's, frozen."""
        s = self.state
        return (s["x_mean"].numpy(), (1.0 / s["x_inv_std"]).numpy(), s["y_mean"].numpy(), s["y_std"].numpy())

    # --- what the fine-tuned model records ---

    def record(self, freeze_layers=0):
        """The fine-tuned model's `training.fineTunedFrom`: which file (name, package version when shipped, sha256,
        size), its shape, and that its normalisation was kept."""
        out = {
            "file": os.path.basename(self.path),
            "path": os.path.abspath(self.path),
            "kind": self.kind,
            "version": package_version(self.path),
            "sha256": self.sha256,
            "bytes": self.bytes,
            "lstm": {"layers": self.layers, "hidden": self.hidden},
            "features": {k: self.layout["features"].get(k) for k in ("name", "version")},
            "normalization": "the base model's, frozen",
            "skeleton": "the base model's reference skeleton",
            "frozenLayers": freeze_layers,
            "dataSources": sorted(self.sources),
        }
        if self.training.get("fineTunedFrom"):
            out["baseFineTunedFrom"] = self.training["fineTunedFrom"]
        return out

    def describe(self, cfg, freeze_layers=0):
        frozen = f", LSTM layers 1-{freeze_layers} frozen" if freeze_layers else ""
        return (f"fine-tuning {self.path} (sha256 {self.sha256[:12]}): {self.layers}x{self.hidden} LSTM, its "
                f"normalisation and layout kept{frozen}; lr {cfg.lr:.3g}")


def sources_of(training):
    """Library ids a fine-tuned model's base was trained on (its `training.fineTunedFrom.dataSources`)."""
    origin = (training or {}).get("fineTunedFrom") or {}
    return set(origin.get("dataSources", []))


def load(path):
    """Reads a base model: a checkpoint (.pt, .pth) written by train.py, or a float .onnx exported by this package."""
    if not os.path.isfile(path):
        raise ModelFileError(f"{path}: not found (expected a .onnx model or a checkpoint .pt of a training run)")
    if path.lower().endswith((".pt", ".pth")):
        return read_checkpoint(path)
    return read_onnx(path)


def read_checkpoint(path):
    try:
        state = torch.load(path, map_location="cpu")
    except Exception as e:  # pickle and zip errors alike: not a checkpoint
        raise ModelFileError(f"{path}: cannot read it as a torch checkpoint ({type(e).__name__}: {e})") from None
    missing = [k for k in ("model", "hyper", "layout") if not isinstance(state, dict) or k not in state]
    if missing:
        raise ModelFileError(f"{path}: not a checkpoint of train.py (no {', '.join(missing)})")
    h = state["hyper"]
    training = state.get("training") or {}
    sources = set(sources_of(training))
    for part in training.get("data", {}).get("train", []):
        described = os.path.join(part.get("path", ""), "dataset.json")
        if os.path.isfile(described):
            with open(described, encoding="utf-8") as f:
                seqs = json.load(f).get("sequences", [])
            names = {f"{s.get('source', '')} {s.get('rig', '')}".lower() for s in seqs}
            sources |= {key for key in LIBRARIES if any(key in n for n in names)}
    layout = state["layout"]
    return BaseModel(path=path, kind="checkpoint", state=dict(state["model"]), layers=int(h["layers"]),
                     hidden=int(h["hidden"]), input_size=int(h["input_size"]), output_size=int(h["output_size"]),
                     layout={k: layout[k] for k in ("frameRate", "features", "skeleton")}, training=training,
                     sources=sources, sha256=sha256_of(path), bytes=os.path.getsize(path))


class _Graph:
    """Constants (initializers and Constant nodes), producers and consumers of an ONNX graph."""

    def __init__(self, path, graph):
        self.path = path
        self.constants = {i.name: numpy_helper.to_array(i) for i in graph.initializer}
        for n in graph.node:
            if n.op_type == "Constant" and n.attribute and n.attribute[0].name == "value":
                self.constants[n.output[0]] = numpy_helper.to_array(n.attribute[0].t)
        self.producer = {o: n for n in graph.node for o in n.output}
        self.consumers = {}
        for n in graph.node:
            for i in n.input:
                self.consumers.setdefault(i, []).append(n)

    def fail(self, what):
        raise ModelFileError(f"{self.path}: {what}; expected the graph that training/export_onnx.py writes "
                             "(see temporalik_train/init_from_model.py)")

    def split(self, node, op):
        """(constant, other input) of a binary node that must be `op` with one constant operand."""
        if node is None or node.op_type != op:
            self.fail(f"found {node.op_type if node is not None else 'nothing'} where a {op} was expected")
        consts = [i for i in node.input if i in self.constants]
        others = [i for i in node.input if i not in self.constants]
        if len(consts) != 1 or len(others) != 1:
            self.fail(f"{op} node '{node.name}' does not take exactly one constant")
        return self.constants[consts[0]].astype(np.float32), others[0]

    def only_consumer(self, name):
        users = self.consumers.get(name, [])
        if len(users) != 1:
            self.fail(f"'{name}' feeds {len(users)} nodes")
        return users[0]


def read_onnx(path):
    try:
        model = onnx.load(path)
    except Exception as e:  # protobuf's DecodeError and friends: not an ONNX file
        raise ModelFileError(f"{path}: cannot read it as an ONNX model ({type(e).__name__}: {e})") from None
    entries = {p.key: p.value for p in model.metadata_props}
    if METADATA_KEY not in entries:
        raise ModelFileError(f"{path}: no '{METADATA_KEY}' metadata entry; is it a Temporal IK model?")
    meta = json.loads(entries[METADATA_KEY])
    if meta.get("format") != "temporalik-model" or meta.get("formatVersion") != 1:
        raise ModelFileError(f"{path}: metadata format is {meta.get('format')} v{meta.get('formatVersion')}, "
                             "expected temporalik-model v1")
    if meta.get("weights", "float32") != "float32" or any(n.op_type == "DynamicQuantizeLSTM"
                                                           for n in model.graph.node):
        origin = (meta.get("quantizedFrom") or {}).get("file", "the float model")
        raise ModelFileError(f"{path}: its weights are {meta.get('weights', 'int8')}; fine-tune the float model it "
                             f"was made from ({origin}) and quantise the result")
    g = _Graph(path, model.graph)

    sub = g.only_consumer("x")
    x_mean, _ = g.split(sub, "Sub")
    if sub.input[0] != "x":
        g.fail("the input normalisation is not x - x_mean")
    x_inv_std, _ = g.split(g.only_consumer(sub.output[0]), "Mul")
    y_mean, scaled = g.split(g.producer.get("y"), "Add")
    y_std, dense_out = g.split(g.producer.get(scaled), "Mul")
    bias, product = g.split(g.producer.get(dense_out), "Add")
    weight_t, _ = g.split(g.producer.get(product), "MatMul")

    state = {"x_mean": x_mean, "x_inv_std": x_inv_std, "y_mean": y_mean, "y_std": y_std,
             "core.dense.weight": np.ascontiguousarray(weight_t.T), "core.dense.bias": bias}
    lstm_nodes = [n for n in model.graph.node if n.op_type == "LSTM"]
    if not lstm_nodes:
        g.fail("no LSTM node")
    sizes = []
    for k, node in enumerate(lstm_nodes):
        attrs = {a.name: onnx.helper.get_attribute_value(a) for a in node.attribute}
        unusual = sorted(a for a, v in attrs.items()
                         if a != "hidden_size" and not (a == "direction" and v == b"forward"))
        inputs = list(node.input) + [""] * 8
        if unusual or inputs[4] or inputs[7]:
            g.fail(f"LSTM node '{node.name}' has attributes {unusual}, sequence_lens or peepholes")
        w, r, b = (g.constants.get(node.input[i]) for i in (1, 2, 3))
        if w is None or r is None or b is None:
            g.fail(f"LSTM node '{node.name}' has weights that are not constants")
        h = int(attrs["hidden_size"])
        if w.shape[:2] != (1, 4 * h) or r.shape != (1, 4 * h, h) or b.shape != (1, 8 * h):
            g.fail(f"LSTM node '{node.name}' has W {list(w.shape)}, R {list(r.shape)}, B {list(b.shape)} for "
                   f"hidden size {h}")
        sizes.append((int(w.shape[2]), h))

        def torch_order(m):
            blocks = m.reshape(4, h, *m.shape[1:])
            return np.ascontiguousarray(np.concatenate([blocks[i] for i in TORCH_GATES_FROM_ONNX]))

        prefix = "core.lstm."
        state[f"{prefix}weight_ih_l{k}"] = torch_order(w[0])
        state[f"{prefix}weight_hh_l{k}"] = torch_order(r[0])
        state[f"{prefix}bias_ih_l{k}"] = torch_order(b[0, :4 * h])
        state[f"{prefix}bias_hh_l{k}"] = torch_order(b[0, 4 * h:])

    input_size, hidden = sizes[0]
    layers, output_size = len(lstm_nodes), int(weight_t.shape[1])
    if any(s != (hidden if k else input_size, hidden) for k, s in enumerate(sizes)) or weight_t.shape[0] != hidden:
        g.fail(f"the LSTM layers' sizes {sizes} and the dense layer's {list(weight_t.shape)} do not chain")
    lstm = meta.get("lstm", {})
    features = meta.get("features", {})
    described = (lstm.get("layers"), lstm.get("hidden"), features.get("inputSize", input_size),
                 features.get("outputSize", output_size))
    if described != (layers, hidden, input_size, output_size):
        raise ModelFileError(f"{path}: its metadata describes {described[0]} x {described[1]} LSTM, "
                             f"{described[2]} in, {described[3]} out, but the graph holds {layers} x {hidden}, "
                             f"{input_size} in, {output_size} out")
    for key, size in (("x_mean", input_size), ("x_inv_std", input_size), ("y_mean", output_size),
                      ("y_std", output_size), ("core.dense.bias", output_size)):
        if state[key].shape != (size,):
            g.fail(f"{key} has shape {list(state[key].shape)}, expected [{size}]")
    for key in ("frameRate", "features", "skeleton"):
        if key not in meta:
            raise ModelFileError(f"{path}: its metadata lacks '{key}'")
    sources = {c["id"] for c in meta.get("dataSources", []) if isinstance(c, dict) and "id" in c}
    return BaseModel(path=path, kind="onnx", state={k: torch.from_numpy(v) for k, v in state.items()},
                     layers=layers, hidden=hidden, input_size=input_size, output_size=output_size,
                     layout={k: meta[k] for k in ("frameRate", "features", "skeleton")},
                     training=meta.get("training") or {}, sources=sources, sha256=sha256_of(path),
                     bytes=os.path.getsize(path))
