"""Specifications of fine-tuning (`train.py --init MODEL`, temporalik_train/init_from_model.py); how to run them:
tests/__init__.py. The shipped model's outputs are compared with ONNX Runtime through the C# CLI (`temporalik model
run`) where it is built or $TEMPORALIK_CLI names it; ONNX Runtime is not a Python dependency here."""

import argparse
import json
import os
import shutil
import subprocess
import sys
import tempfile
import unittest

import numpy as np

# No threads.limit here: torch allows it once per process, and test_training (loaded in the same run) calls it.
import onnx
import torch
from onnx import numpy_helper

from temporalik_train import configs
from temporalik_train.dataset import DataSet, DataSetError, normalisation
from temporalik_train.init_from_model import ModelFileError, load, sha256_of
from temporalik_train.model import TemporalIKNet
from temporalik_train.model_format import export_model
from temporalik_train.quantization import quantize_file
from temporalik_train.trainer import config_from

from . import synthetic

TRAINING = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
REPO = os.path.dirname(TRAINING)
SHIPPED = os.path.join(REPO, "Packages", "com.temporalik", "Runtime", "Models")
LAYERS, HIDDEN = 2, 12
NORMALISATION = ("x_mean", "x_inv_std", "y_mean", "y_std")


def script(name, *args):
    return subprocess.run([sys.executable, "-s", os.path.join(TRAINING, name), *args],
                          capture_output=True, text=True, timeout=300)


def metadata(path):
    return json.loads({p.key: p.value for p in onnx.load(path).metadata_props}["temporalik"])


def initializers(path):
    return {i.name: numpy_helper.to_array(i) for i in onnx.load(path).graph.initializer}


def temporalik_cli():
    """The command that runs the C# CLI: $TEMPORALIK_CLI (a temporalik.dll or an executable), else the checkout's
    Release build; None when neither is there."""
    path = os.environ.get("TEMPORALIK_CLI") or os.path.join(REPO, "src", "TemporalIK.Cli", "bin", "Release",
                                                            "net10.0", "temporalik.dll")
    if not os.path.isfile(path):
        return None
    if path.endswith(".dll"):
        dotnet = shutil.which("dotnet")
        return [dotnet, path] if dotnet else None
    return [path]


def model_run_input(ticks, inputs):
    """`temporalik model run`'s fixed input: x[t, i] = sin(0.37 t + 0.11 i)."""
    t, i = np.meshgrid(np.arange(ticks), np.arange(inputs), indexing="ij")
    return np.sin(0.37 * t + 0.11 * i).astype(np.float32)


class BaseModels(unittest.TestCase):
    """A small base model with weights and a normalisation of its own (not the fine-tuning data's statistics),
    exported as train.py exports, on the synthetic head-aligned layout."""

    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.dir = os.path.join(cls.tmp.name, "head")
        cls.paper_dir = os.path.join(cls.tmp.name, "paper")
        synthetic.generate(cls.dir, frames=3000, layout_name="head-aligned", seed=3)
        synthetic.generate(cls.paper_dir, frames=3000, layout_name="paper", seed=4)
        ds = DataSet(cls.dir)
        g = np.random.default_rng(7)
        torch.manual_seed(7)
        stats = (g.normal(size=ds.input_size), g.uniform(0.5, 2.0, ds.input_size),
                 g.normal(size=ds.output_size), g.uniform(0.5, 2.0, ds.output_size))
        cls.net = TemporalIKNet(ds.input_size, ds.output_size, LAYERS, HIDDEN, 0.0, *stats).eval()
        cls.layout = {"frameRate": ds.frame_rate, "features": ds.features, "skeleton": ds.skeleton}
        cls.base = os.path.join(cls.tmp.name, "base", "model.onnx")
        export_model(cls.net, cls.layout, {"epochs": 1}, {"cmu-train/01_01.bvh cmu"}, cls.base, reference_x=ds.x)

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def copy_with(self, edit_json):
        """A copy of the head-aligned fixture with its dataset.json edited."""
        d = tempfile.mkdtemp(dir=self.tmp.name)
        for f in ("x.npy", "y.npy"):
            shutil.copy(os.path.join(self.dir, f), d)
        with open(os.path.join(self.dir, "dataset.json")) as f:
            desc = json.load(f)
        edit_json(desc)
        with open(os.path.join(d, "dataset.json"), "w") as f:
            json.dump(desc, f)
        return d

    @staticmethod
    def args(**given):
        options = dict(config="smoke", minutes=None, epochs=None, patience=None, hidden=None, layers=None,
                       window=None, burnin=None, batch=None, lr=None, set=[], freeze_layers=0)
        options.update(given)
        return argparse.Namespace(**options)


def other_bodies(description):
    """Edits a dataset.json as if its takes were of other people: another mean skeleton and body size."""
    skeleton = description["skeleton"]
    skeleton["restOffsets"] = [[v * 1.1 for v in offset] for offset in skeleton["restOffsets"]]
    skeleton["bodySize"] = 1.4


class ReadingAModel(BaseModels):
    def test_an_exported_model_reads_back_into_exactly_the_network_that_was_exported(self):
        base = load(self.base)
        self.assertEqual((base.layers, base.hidden, base.input_size, base.output_size), (LAYERS, HIDDEN, 35, 129))
        net = base.network().eval()
        original = self.net.state_dict()
        self.assertEqual(sorted(net.state_dict()), sorted(original))
        for name, value in net.state_dict().items():
            self.assertTrue(torch.equal(value, original[name]), name)
        x = torch.from_numpy(np.random.default_rng(2).normal(size=(2, 9, 35)).astype(np.float32))
        h0, c0 = torch.randn(LAYERS, 2, HIDDEN), torch.randn(LAYERS, 2, HIDDEN)
        with torch.no_grad():
            for got, want in zip(net(x, h0, c0), self.net(x, h0, c0)):
                self.assertTrue(torch.equal(got, want))

    def test_a_checkpoint_reads_back_into_its_network_and_layout(self):
        path = os.path.join(self.tmp.name, "checkpoint.pt")
        torch.save({"model": self.net.state_dict(), "hyper": self.net.hyperparameters(),
                    "layout": dict(self.layout, inputSize=35, outputSize=129), "epoch": 1}, path)
        base = load(path)
        self.assertEqual(base.kind, "checkpoint")
        self.assertEqual(base.layout["features"], self.layout["features"])
        for name, value in base.network().state_dict().items():
            self.assertTrue(torch.equal(value, self.net.state_dict()[name]), name)

    def test_the_shipped_models_read_back_and_re_export_to_their_own_weights(self):
        for name in ("temporalik-default.onnx", "temporalik-fast.onnx"):
            path = os.path.join(SHIPPED, name)
            base = load(path)
            meta = metadata(path)
            self.assertEqual((base.layers, base.hidden), (meta["lstm"]["layers"], meta["lstm"]["hidden"]))
            with open(os.path.join(SHIPPED, "..", "..", "package.json")) as f:
                self.assertEqual(base.record()["version"], json.load(f)["version"])
            out = os.path.join(self.tmp.name, "again", name)
            export_model(base.network(), base.layout, {}, set(), out)
            shipped, again = initializers(path), initializers(out)
            self.assertEqual(sorted(again), sorted(shipped), name)
            for key, value in shipped.items():
                np.testing.assert_array_equal(again[key], value, err_msg=f"{name}: {key}")

    def test_the_network_read_from_the_shipped_model_gives_onnx_runtimes_outputs(self):
        cli = temporalik_cli()
        if cli is None:
            self.skipTest("no built C# CLI (dotnet build -c Release src/TemporalIK.Cli, or set TEMPORALIK_CLI)")
        path = os.path.join(SHIPPED, "temporalik-default.onnx")
        ticks = 40
        r = subprocess.run(cli + ["model", "run", path, "--ticks", str(ticks)], capture_output=True, text=True,
                           timeout=120)
        self.assertEqual(r.returncode, 0, r.stderr)
        ort = json.loads(r.stdout)
        net = load(path).network().eval()
        x = torch.from_numpy(model_run_input(ticks, net.input_size))[None]
        with torch.no_grad():
            y, _, _ = net(x, *net.zero_state(1))
        for run in ("stepped", "sequence"):
            got = np.asarray(ort[run], dtype=np.float32).reshape(ticks, net.output_size)
            np.testing.assert_allclose(y[0].numpy(), got, rtol=0, atol=1e-5, err_msg=run)

    def test_a_quantised_model_is_refused_with_the_float_model_named(self):
        q = quantize_file(self.base, os.path.join(self.tmp.name, "q", "model.int8.onnx"))
        with self.assertRaisesRegex(ModelFileError, r"int8; fine-tune the float model it was made from \(model.onnx\)"):
            load(q["path"])

    def test_a_file_that_is_no_model_is_refused_by_name(self):
        with self.assertRaisesRegex(ModelFileError, "missing.onnx: not found"):
            load(os.path.join(self.tmp.name, "missing.onnx"))
        with self.assertRaisesRegex(ModelFileError, "cannot read it as an ONNX model"):
            load(os.path.join(self.dir, "dataset.json"))


class Configuration(BaseModels):
    def test_the_base_models_shape_wins_over_the_configs_and_the_learning_rate_is_a_tenth(self):
        cfg = load(self.base).configure(config_from(self.args()), self.args())
        self.assertEqual((cfg.layers, cfg.hidden), (LAYERS, HIDDEN))
        self.assertNotEqual(configs.SMOKE.hidden, HIDDEN)
        self.assertAlmostEqual(cfg.lr, configs.SMOKE.lr / 10)
        given = load(self.base).configure(config_from(self.args(lr=5e-3)), self.args(lr=5e-3))
        self.assertEqual(given.lr, 5e-3)

    def test_an_option_that_contradicts_the_base_models_shape_is_refused(self):
        base = load(self.base)
        with self.assertRaisesRegex(SystemExit, "--hidden 16 contradicts --init .*a 2 x 12 LSTM"):
            base.configure(config_from(self.args(hidden=16)), self.args(hidden=16))
        with self.assertRaisesRegex(SystemExit, "--layers 3 contradicts"):
            base.configure(config_from(self.args(set=["layers=3"])), self.args(set=["layers=3"]))
        with self.assertRaisesRegex(SystemExit, "--freeze-layers 3: the base model has 2 LSTM layers"):
            base.configure(config_from(self.args()), self.args(freeze_layers=3))
        same = base.configure(config_from(self.args(hidden=HIDDEN)), self.args(hidden=HIDDEN))
        self.assertEqual(same.hidden, HIDDEN)


class Layout(BaseModels):
    def test_a_data_set_whose_layout_differs_is_refused_naming_the_first_differing_field(self):
        def rename(d):
            d["features"]["input"][3]["name"] = "leftHand.pos"
        with self.assertRaisesRegex(DataSetError, r"at features\.input\[3\]\.name: the model has leftHand\.position, "
                                                  r"the data set leftHand\.pos"):
            load(self.base).check_layout(DataSet(self.copy_with(rename)))

    def test_a_layout_that_gains_a_column_is_refused(self):
        def grow(d):
            d["features"]["input"].append({"name": "extra", "offset": 35, "size": 1, "kind": "height"})
            d["inputSize"] = 36
        d = self.copy_with(grow)
        np.save(os.path.join(d, "x.npy"), np.zeros((3000, 36), dtype=np.float32))
        with self.assertRaisesRegex(DataSetError, r"at features\.input\[10\]: the model has \(absent\)"):
            load(self.base).check_layout(DataSet(d))

    def test_another_frame_rate_or_skeleton_hierarchy_is_refused_but_other_bodies_are_not(self):
        def rate(d):
            d["frameRate"] = 60.0
        with self.assertRaisesRegex(DataSetError, "at frameRate: the model has 50.0, the data set 60.0"):
            load(self.base).check_layout(DataSet(self.copy_with(rate)))

        def hierarchy(d):
            d["skeleton"]["parents"][4] = 2
        with self.assertRaisesRegex(DataSetError, r"at skeleton\.parents\[4\]: the model has 3, the data set 2"):
            load(self.base).check_layout(DataSet(self.copy_with(hierarchy)))
        # A data set's reference skeleton is the mean of its bodies: new people have other proportions.
        load(self.base).check_layout(DataSet(self.copy_with(other_bodies)))

    def test_train_py_refuses_another_layout_before_training(self):
        r = script("train.py", "--smoke", "--init", self.base, "--train", self.paper_dir,
                   "--out", os.path.join(self.tmp.name, "refused"))
        self.assertEqual(r.returncode, 2, r.stderr)
        self.assertIn("differs from the base model's", r.stderr)
        self.assertIn("at features.name: the model has head-aligned, the data set paper", r.stderr)
        self.assertNotIn("epoch", r.stdout)


class FineTuning(BaseModels):
    def fine_tune(self, name, *extra, base=None, data=None):
        out = os.path.join(self.tmp.name, name)
        data = data or self.dir
        r = script("train.py", "--smoke", "--init", base or self.base, "--train", data, "--val", data,
                   "--out", out, *extra)
        self.assertEqual(r.returncode, 0, r.stderr)
        return r, os.path.join(out, "model.onnx")

    def test_a_fine_tuned_model_keeps_the_base_models_layout_normalisation_and_skeleton_and_names_it(self):
        data = self.copy_with(other_bodies)
        r, path = self.fine_tune("tuned", data=data)
        self.assertIn("fine-tuning", r.stdout)
        meta = metadata(path)
        origin = meta["training"]["fineTunedFrom"]
        self.assertEqual(origin["file"], "model.onnx")
        self.assertEqual(origin["sha256"], sha256_of(self.base))
        self.assertEqual(origin["bytes"], os.path.getsize(self.base))
        self.assertEqual(origin["lstm"], {"layers": LAYERS, "hidden": HIDDEN})
        self.assertEqual(meta["training"]["data"]["train"][0]["path"], os.path.abspath(data))
        self.assertAlmostEqual(meta["training"]["config"]["lr"], configs.SMOKE.lr / 10)
        self.assertEqual(meta["lstm"], {"layers": LAYERS, "hidden": HIDDEN})
        base_meta = metadata(self.base)
        for key in ("frameRate", "features", "skeleton"):
            self.assertEqual(meta[key], base_meta[key], key)
        self.assertNotEqual(meta["skeleton"], DataSet(data).skeleton, "the data's mean body is not the model's")
        self.assertIn("mocap.cs.cmu.edu", meta["license"], "the base model's data is credited")

        tuned, base = initializers(path), initializers(self.base)
        recomputed = normalisation(DataSet(data))
        for name in NORMALISATION:
            np.testing.assert_array_equal(tuned[name], base[name], err_msg=name)
        self.assertFalse(np.allclose(base["x_mean"], recomputed[0]), "the base's statistics are not the data's")
        weights = load(path).network().state_dict()
        self.assertFalse(torch.equal(weights["core.dense.weight"], self.net.state_dict()["core.dense.weight"]),
                         "fine-tuning changed the weights")

    def test_frozen_layers_keep_the_base_models_weights(self):
        _, path = self.fine_tune("frozen", "--freeze-layers", "1")
        tuned, base = load(path).network().state_dict(), self.net.state_dict()
        for name in ("weight_ih", "weight_hh", "bias_ih", "bias_hh"):
            self.assertTrue(torch.equal(tuned[f"core.lstm.{name}_l0"], base[f"core.lstm.{name}_l0"]), name)
        self.assertFalse(torch.equal(tuned["core.lstm.weight_hh_l1"], base["core.lstm.weight_hh_l1"]))
        self.assertEqual(metadata(path)["training"]["fineTunedFrom"]["frozenLayers"], 1)

    def test_fine_tuning_from_a_checkpoint_of_a_fine_tuned_run_goes_on_crediting_the_first_base(self):
        _, first = self.fine_tune("first")
        checkpoint = os.path.join(os.path.dirname(first), "checkpoint-best.pt")
        _, second = self.fine_tune("second-from-checkpoint", base=checkpoint)
        origin = metadata(second)["training"]["fineTunedFrom"]
        self.assertEqual((origin["kind"], origin["sha256"]), ("checkpoint", sha256_of(checkpoint)))
        self.assertEqual(origin["baseFineTunedFrom"]["sha256"], sha256_of(self.base))
        self.assertIn("mocap.cs.cmu.edu", metadata(second)["license"])


if __name__ == "__main__":
    unittest.main()
