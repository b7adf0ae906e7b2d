"""Specifications of the trainer (how to run them: tests/__init__.py)."""

import argparse
import json
import os
import subprocess
import sys
import tempfile
import unittest

import numpy as np

from temporalik_train import threads

threads.limit(1)

import onnx  # noqa: E402
import torch  # noqa: E402

from temporalik_train import configs  # noqa: E402
from temporalik_train.dataset import DataSet, DataSetError, WorldXZ, merged, normalisation  # noqa: E402
from temporalik_train.model import TemporalIKNet  # noqa: E402
from temporalik_train.model_format import attribution, export_model, verify  # noqa: E402
from temporalik_train.model_metrics import AnnotateError, metrics_from  # noqa: E402
from temporalik_train.trainer import (ContactLoss, PositionLoss, WeightAverage, WindowBatcher,  # noqa: E402
                                      column_weights, config_from, cosine_lr, selection_set)

from . import synthetic  # noqa: E402

TRAINING = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def script(name, *args):
    """Runs one of the command-line scripts at the top of training/ as a user would."""
    return subprocess.run([sys.executable, "-s", os.path.join(TRAINING, name), *args],
                          capture_output=True, text=True, timeout=120)


def read_json(path):
    with open(path) as f:
        return json.load(f)


def write_json(value, path):
    with open(path, "w") as f:
        json.dump(value, f)


class Fixture(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.dir = os.path.join(cls.tmp.name, "head")
        cls.paper_dir = os.path.join(cls.tmp.name, "paper")
        synthetic.generate(cls.dir, frames=3000, layout_name="head-aligned", seed=3)
        synthetic.generate(cls.paper_dir, frames=3000, layout_name="paper", seed=4)

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def copy_with(self, edit_json=None, x=None, y=None):
        """A broken copy of the head-aligned fixture."""
        d = tempfile.mkdtemp(dir=self.tmp.name)
        desc = read_json(os.path.join(self.dir, "dataset.json"))
        if edit_json:
            edit_json(desc)
        write_json(desc, os.path.join(d, "dataset.json"))
        np.save(os.path.join(d, "x.npy"), np.load(os.path.join(self.dir, "x.npy")) if x is None else x)
        np.save(os.path.join(d, "y.npy"), np.load(os.path.join(self.dir, "y.npy")) if y is None else y)
        return d


class Windows(Fixture):
    def test_a_window_never_crosses_a_sequence_boundary(self):
        ds = DataSet(self.dir)
        total = 48
        starts = ds.window_starts(total)
        seq_of_row = np.repeat(np.arange(len(ds.sequences)), [n for _, n in ds.sequences])
        self.assertTrue(np.all(seq_of_row[starts] == seq_of_row[starts + total - 1]))
        self.assertEqual(len(starts), sum(max(0, n - total + 1) for _, n in ds.sequences))

    def test_burn_in_frames_carry_no_loss_except_from_a_recording_start(self):
        ds = DataSet(self.dir)
        batcher = WindowBatcher(ds, burnin=8, window=16, translation=0.0, rng=None)
        first = ds.sequences[1][0]
        _, _, mask, _ = batcher([first, first + 1])
        self.assertTrue(torch.all(mask[0] == 1))
        self.assertTrue(torch.all(mask[1, :8] == 0) and torch.all(mask[1, 8:] == 1))

    def test_translation_shifts_every_world_xz_column_of_a_window_by_one_offset(self):
        ds = DataSet(self.paper_dir)
        starts = ds.window_starts(20)[:64:7]
        plain = WindowBatcher(ds, 0, 20, 0.0, None)(starts)
        moved = WindowBatcher(ds, 0, 20, 2.0, np.random.default_rng(0))(starts)
        dx, dy = (moved[0] - plain[0]).numpy(), (moved[1] - plain[1]).numpy()
        wx = ds.world_xz
        offset_x, offset_z = dx[:, :1, wx.input[0, 0]], dx[:, :1, wx.input[0, 1]]
        self.assertGreater(np.abs(offset_x).max(), 0.1)
        for cols, delta in ((wx.input, dx), (wx.output, dy)):
            for column, offset in ((cols[:, 0], offset_x), (cols[:, 1], offset_z)):
                shifted = delta[:, :, column]
                np.testing.assert_allclose(shifted, np.broadcast_to(offset[..., None], shifted.shape), atol=1e-5)
        untouched_in = np.setdiff1d(np.arange(ds.input_size), wx.input.ravel())
        untouched_out = np.setdiff1d(np.arange(ds.output_size), wx.output.ravel())
        self.assertEqual(np.abs(dx[:, :, untouched_in]).max(), 0.0)
        self.assertEqual(np.abs(dy[:, :, untouched_out]).max(), 0.0)

    def test_the_head_aligned_layout_is_never_translated(self):
        ds = DataSet(self.dir)
        self.assertTrue(ds.world_xz.empty)
        self.assertEqual(WindowBatcher(ds, 0, 16, 2.0, np.random.default_rng(0)).translation, 0.0)

    def test_merged_sets_keep_their_sequence_boundaries(self):
        a, b = DataSet(self.dir), DataSet(self.dir)
        m = merged([a, b])
        self.assertEqual(m.frames, 2 * a.frames)
        self.assertEqual(m.sequences[len(a.sequences)], (a.frames, a.sequences[0][1]))


class WorldXZForms(unittest.TestCase):
    def test_flat_pair_and_axis_forms_mean_the_same_columns(self):
        flat = WorldXZ.parse({"input": [0, 2, 9, 11], "output": [0, 2]}, 27, 129, "t")
        pairs = WorldXZ.parse({"input": [[0, 2], [9, 11]], "output": [[0, 2]]}, 27, 129, "t")
        axes = WorldXZ.parse({"input": {"x": [0, 9], "z": [2, 11]}, "output": {"x": [0], "z": [2]}}, 27, 129, "t")
        for w in (pairs, axes):
            np.testing.assert_array_equal(w.input, flat.input)
            np.testing.assert_array_equal(w.output, flat.output)
        self.assertTrue(WorldXZ.parse([], 27, 129, "t").empty)
        self.assertTrue(WorldXZ.parse({"input": [], "output": []}, 27, 129, "t").empty)

    def test_odd_or_out_of_range_columns_are_refused(self):
        with self.assertRaisesRegex(DataSetError, "odd length"):
            WorldXZ.parse({"input": [0, 2, 9]}, 27, 129, "set/dataset.json")
        with self.assertRaisesRegex(DataSetError, "outside 0..26"):
            WorldXZ.parse({"input": [0, 27]}, 27, 129, "set/dataset.json")


class BadDataSets(Fixture):
    def test_frames_that_differ_between_x_and_y_are_named(self):
        y = np.load(os.path.join(self.dir, "y.npy"))[:-1]
        with self.assertRaisesRegex(DataSetError, "x.npy has 3000 frames but y.npy has 2999"):
            DataSet(self.copy_with(y=y))

    def test_sequences_must_cover_the_rows_in_order(self):
        def gap(d):
            d["sequences"][1]["start"] += 1
        with self.assertRaisesRegex(DataSetError, r"sequences\[1\].*expected start"):
            DataSet(self.copy_with(gap))

    def test_non_finite_values_are_located(self):
        x = np.load(os.path.join(self.dir, "x.npy"))
        x[17, 4] = np.nan
        with self.assertRaisesRegex(DataSetError, "x.npy: 1 non-finite values, first at row 17 column 4"):
            DataSet(self.copy_with(x=x))

    def test_float64_arrays_are_refused(self):
        x = np.load(os.path.join(self.dir, "x.npy")).astype(np.float64)
        with self.assertRaisesRegex(DataSetError, "dtype float64, expected float32"):
            DataSet(self.copy_with(x=x))

    def test_a_layout_that_does_not_cover_the_columns_is_refused(self):
        def shrink(d):
            d["features"]["output"].pop()
        with self.assertRaisesRegex(DataSetError, "features.output covers 123 columns but outputSize is 129"):
            DataSet(self.copy_with(shrink))

    def test_an_unknown_format_version_is_refused(self):
        def bump(d):
            d["formatVersion"] = 2
        with self.assertRaisesRegex(DataSetError, "formatVersion 2 is not supported"):
            DataSet(self.copy_with(bump))


class Positions(Fixture):
    @staticmethod
    def layout(blocks):
        """An output layout: a position, then `blocks` rotation6d blocks."""
        out = [{"name": "Hips.position", "offset": 0, "size": 3, "kind": "position"}]
        out += [{"name": f"J{i}.rotation", "offset": 3 + 6 * i, "size": 6, "kind": "rotation6d"} for i in range(blocks)]
        return {"output": out}

    def test_the_extended_output_is_orthonormal_with_its_third_column_appended(self):
        loss = PositionLoss(np.zeros((3, 12), np.float32), np.zeros(9, np.float32), np.ones(9, np.float32), 0.1,
                            self.layout(1))
        y = torch.tensor([[[0.5, 1.0, 2.0, 2.0, 0.0, 0.0, 1.0, 1.0, 0.0]]])   # a = 2x, b = x + y
        e = loss.extended(y)[0, 0].tolist()
        self.assertEqual(e[:3], [0.5, 1.0, 2.0])
        for got, want in zip(e[3:], [1, 0, 0, 0, 1, 0, 0, 0, 1]):
            self.assertAlmostEqual(got, want, places=6)

    def test_the_position_loss_is_zero_on_the_target_and_scores_joint_distances_off_it(self):
        # Joint 0 at the position columns; joint 1 hangs 0.5 along the block's b (y) column from it.
        m = np.zeros((6, 12), np.float32)
        for a in range(3):
            m[a, a] = m[3 + a, a] = 1.0
            m[3 + a, 6 + a] = 0.5
        y_std = np.full(9, 2.0, dtype=np.float32)
        loss = PositionLoss(m, np.zeros(9, np.float32), y_std, 0.1, self.layout(1))
        target = torch.tensor([[[0.0, 0.0, 0.0, 0.5, 0.0, 0.0, 0.0, 0.5, 0.0]]])   # normalised: a = x, b = y raw
        squared, distance = loss.per_frame(target.clone(), target)
        self.assertAlmostEqual(float(squared), 0.0, places=10)
        pred = target.clone()
        pred[0, 0, 0] = 0.05                                  # raw 0.1: both joints move 0.1 along x
        pred[0, 0, 6], pred[0, 0, 7] = 0.5, 0.0               # b turns from y to x: joint 1 moves 0.5 (y -> x)
        pred[0, 0, 3], pred[0, 0, 4] = 0.0, -0.5              # and a to -y, keeping a right-handed frame
        squared, distance = loss.per_frame(pred, target)
        d1 = ((0.1 + 0.5) ** 2 + 0.5 ** 2) ** 0.5
        self.assertAlmostEqual(float(distance), (0.1 + d1) / 2, places=5)
        self.assertAlmostEqual(float(squared), (0.01 + d1 ** 2) / 2 / 0.01, places=4)
        self.assertAlmostEqual(float(loss(pred, target, torch.ones(1, 1))), float(squared), places=5)

    def test_each_bodys_own_skeleton_moves_its_joints_where_the_reference_map_would_for_that_skeleton(self):
        # Two joints: the root at the position columns, and J1 hanging from it by the skeleton's offset, turned by
        # the root's rotation block. The map holds offset (0, 0.5, 0); a body's own offset (0.3, 0.2, 0.1) must move
        # J1 by R . (0.3, 0.2, 0.1), which the map cannot know.
        layout = {"output": [{"name": "Hips.position", "offset": 0, "size": 3, "kind": "position"},
                             {"name": "Hips.rotation", "offset": 3, "size": 6, "kind": "rotation6d"},
                             {"name": "J1.rotation", "offset": 9, "size": 6, "kind": "rotation6d"}]}
        skeleton = {"joints": ["Hips", "J1"], "parents": [-1, 0]}
        m = np.zeros((6, 21), np.float32)
        for a in range(3):
            m[a, a] = m[3 + a, a] = 1.0
            m[3 + a, 6 + a] = 0.5
        loss = PositionLoss(m, np.zeros(15, np.float32), np.ones(15, np.float32), 0.1, layout, skeleton)
        # Root at (1, 0, 0), turned 90 degrees about y: x -> -z, y -> y, z -> x.
        y = torch.tensor([[[1.0, 0.0, 0.0, 0.0, 0.0, -1.0, 0.0, 1.0, 0.0] + [1, 0, 0, 0, 1, 0]]])
        body = torch.tensor([[[0.0, 0.0, 0.0], [0.3, 0.2, 0.1]]])
        p = loss.positions(y, body)[0, 0]
        for got, want in zip(p[1].tolist(), [1.0 + 0.1, 0.2, -0.3]):
            self.assertAlmostEqual(got, want, places=6)
        reference = torch.tensor([[[0.0, 0.0, 0.0], [0.0, 0.5, 0.0]]])
        squared_map, _ = loss.per_frame(y * 0.9, y)
        squared_fk, _ = loss.per_frame(y * 0.9, y, reference)
        self.assertAlmostEqual(float(squared_fk), float(squared_map), places=5)

    def test_device_joints_weigh_more_in_the_position_loss_when_asked(self):
        layout = self.layout(1)
        skeleton = {"joints": ["Hips", "Head"], "parents": [-1, 0]}
        m = np.zeros((6, 12), np.float32)
        for a in range(3):
            m[a, a] = m[3 + a, a] = 1.0
            m[3 + a, 6 + a] = 0.5
        plain = PositionLoss(m, np.zeros(9, np.float32), np.ones(9, np.float32), 0.1, layout, skeleton)
        heavy = PositionLoss(m, np.zeros(9, np.float32), np.ones(9, np.float32), 0.1, layout, skeleton, {"Head": 3})
        target = torch.tensor([[[0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0]]])
        pred = target.clone()
        pred[0, 0, 6], pred[0, 0, 7] = 1.0, 0.0          # only the Head moves (b turns from y to x)
        pred[0, 0, 3], pred[0, 0, 4] = 0.0, -1.0
        self.assertAlmostEqual(float(heavy.per_frame(pred, target)[0]) / float(plain.per_frame(pred, target)[0]),
                               1.5, places=5)   # weights (1, 3) scaled to mean 1: (0.5, 1.5) against (1, 1)
        with self.assertRaises(SystemExit):
            PositionLoss(m, np.zeros(9, np.float32), np.ones(9, np.float32), 0.1, layout, skeleton, {"Nose": 2})

    def test_the_data_sets_position_map_is_read_dense(self):
        def add(d):
            d["positionMap"] = {"shape": [6, 192], "rows": [0, 3, 3], "columns": [0, 0, 191],
                                "values": [1.0, 1.0, 0.25]}
        ds = DataSet(self.copy_with(add))
        self.assertEqual(ds.position_map.shape, (6, 192))
        self.assertEqual(float(ds.position_map[3, 191]), 0.25)
        self.assertEqual(float(ds.position_map.sum()), 2.25)
        self.assertIsNone(DataSet(self.dir).position_map)

    def test_a_position_map_that_does_not_fit_the_outputs_is_refused(self):
        def wrong(d):
            d["positionMap"] = {"shape": [6, 192], "rows": [6], "columns": [0], "values": [1.0]}
        with self.assertRaisesRegex(DataSetError, "positionMap: an entry lies outside the shape"):
            DataSet(self.copy_with(wrong))

        def short(d):
            d["positionMap"] = {"shape": [6, 129], "rows": [], "columns": [], "values": []}
        with self.assertRaisesRegex(DataSetError, r"positionMap: shape \[6, 129\].*expected \[3 x joints, 192\]"):
            DataSet(self.copy_with(short))

    def test_training_with_a_position_loss_needs_the_map(self):
        r = script("train.py", "--smoke", "--set", "position_loss=1", "--train", self.dir, "--val", self.dir,
                   "--out", os.path.join(self.tmp.name, "nomap"))
        self.assertNotEqual(r.returncode, 0)
        self.assertIn("position_loss needs a positionMap", r.stderr)


class Network(Fixture):
    def test_normalisation_is_inside_the_graph(self):
        ds = DataSet(self.dir)
        stats = normalisation(ds)
        net = TemporalIKNet(ds.input_size, ds.output_size, 2, 8, 0.0, *stats).eval()
        x = torch.from_numpy(ds.x[None, :20])
        h0, c0 = net.zero_state(1)
        y, _, _ = net(x, h0, c0)
        yn, _, _ = net.core((x - torch.from_numpy(stats[0])) / torch.from_numpy(stats[1]))
        expected = yn * torch.from_numpy(stats[3]) + torch.from_numpy(stats[2])
        torch.testing.assert_close(y, expected, atol=1e-5, rtol=1e-5)

    def test_stepping_with_carried_state_equals_the_whole_sequence(self):
        net = TemporalIKNet(5, 3, 2, 8).eval()
        x = torch.randn(1, 30, 5)
        h, c = net.zero_state(1)
        whole, hn, cn = net(x, h, c)
        steps = []
        for t in range(30):
            y, h, c = net(x[:, t:t + 1], h, c)
            steps.append(y)
        torch.testing.assert_close(torch.cat(steps, 1), whole, atol=1e-5, rtol=1e-5)
        torch.testing.assert_close(h, hn, atol=1e-5, rtol=1e-5)


class Contacts(unittest.TestCase):
    def test_contact_logits_are_scored_by_cross_entropy_and_left_out_of_the_pose_error(self):
        features = {"output": [{"name": "Hips.position", "offset": 0, "size": 3, "kind": "position"},
                               {"name": "LeftFoot.contact", "offset": 3, "size": 1, "kind": "contactLogit"}]}
        weights = column_weights(features, {})
        self.assertEqual(weights.tolist(), [1.0, 1.0, 1.0, 0.0])
        loss = ContactLoss([3])
        labels = torch.tensor([[[0.0, 0.0, 0.0, 1.0], [0.0, 0.0, 0.0, 0.0]]])
        sure = torch.tensor([[[0.0, 0.0, 0.0, 8.0], [0.0, 0.0, 0.0, -8.0]]])
        wrong = -sure
        self.assertLess(float(loss(sure, labels, torch.ones(1, 2))), 1e-3)
        self.assertGreater(float(loss(wrong, labels, torch.ones(1, 2))), 7.9)
        self.assertEqual(loss.per_frame(sure, labels)[1].tolist(), [[1.0, 1.0]])
        heavy = ContactLoss([3], positive_weight=4.0)
        self.assertAlmostEqual(float(heavy(wrong[:, :1], labels[:, :1], torch.ones(1, 1))),
                               4 * float(loss(wrong[:, :1], labels[:, :1], torch.ones(1, 1))), places=4)


class CommandLineConfig(unittest.TestCase):
    @staticmethod
    def args(**given):
        options = dict(config="smoke", minutes=None, epochs=None, patience=None, hidden=None, layers=None,
                       window=None, burnin=None, batch=None, lr=None, set=[])
        options.update(given)
        return argparse.Namespace(**options)

    def test_set_changes_any_field_and_an_option_of_its_own_wins_over_it(self):
        cfg = config_from(self.args(set=["burnin=4", "ema=0.9", "hidden=8"], hidden=12, epochs=3))
        self.assertEqual((cfg.burnin, cfg.ema, cfg.hidden, cfg.max_epochs), (4, 0.9, 12, 3))
        self.assertEqual(cfg.window, configs.SMOKE.window)

    def test_an_unknown_schedule_or_field_is_refused_before_any_data_is_read(self):
        with self.assertRaisesRegex(SystemExit, "unknown lr_schedule 'weekly'"):
            config_from(self.args(set=["lr_schedule=weekly"]))
        with self.assertRaisesRegex(SystemExit, "--set widht=3: expected KEY=VALUE"):
            config_from(self.args(set=["widht=3"]))


class Selection(unittest.TestCase):
    def test_the_new_people_set_picks_the_epoch_unless_another_set_or_the_mean_is_named(self):
        names = ["val-cmu", "val-accad", "val-mhad"]
        self.assertEqual(selection_set(None, names), 2)
        self.assertEqual(selection_set("val-accad", names), 1)
        self.assertIsNone(selection_set("mean", names))
        self.assertIsNone(selection_set(None, ["val-cmu", "val-accad"]))

    def test_an_unknown_set_is_refused_with_the_names_there_are(self):
        with self.assertRaisesRegex(SystemExit, "--select-on val-mhda: no such validation set.*val-cmu, val-mhad"):
            selection_set("val-mhda", ["val-cmu", "val-mhad"])


class Schedule(unittest.TestCase):
    def test_cosine_time_anneals_from_lr_to_its_floor_over_the_budget(self):
        self.assertAlmostEqual(cosine_lr(1e-3, 1e-5, 0.0), 1e-3)
        self.assertAlmostEqual(cosine_lr(1e-3, 1e-5, 0.5), (1e-3 + 1e-5) / 2)
        self.assertAlmostEqual(cosine_lr(1e-3, 1e-5, 1.0), 1e-5)
        self.assertAlmostEqual(cosine_lr(1e-3, 1e-5, 1.7), 1e-5)


class Averaging(unittest.TestCase):
    def test_the_average_follows_the_weights_with_a_decay_that_ramps_up(self):
        layer = torch.nn.Linear(2, 1)
        average = WeightAverage(layer, decay=0.5)
        start = layer.weight.detach().clone()
        with torch.no_grad():
            layer.weight.add_(1.0)
        average.update()   # first step: decay min(0.5, 2/11) = 2/11
        torch.testing.assert_close(average.average[0], start * 2 / 11 + layer.weight.detach() * 9 / 11)
        before = average.average[0].clone()
        with torch.no_grad():
            layer.weight.add_(1.0)
        for t in range(2, 14):
            average.update()   # 3/12, 4/13, ... then capped at 0.5 from the eighth step on
            d = min(0.5, (1 + t) / (10 + t))
            before = d * before + (1 - d) * layer.weight.detach()
        torch.testing.assert_close(average.average[0], before)

    def test_swapping_in_shows_the_average_and_swapping_out_restores_the_trained_weights(self):
        layer = torch.nn.Linear(3, 2)
        average = WeightAverage(layer, decay=0.9)
        with torch.no_grad():
            layer.weight.mul_(-2.0)
        trained = layer.weight.detach().clone()
        average.update()
        average.swap_in()
        torch.testing.assert_close(layer.weight.detach(), average.average[0])
        self.assertFalse(torch.equal(layer.weight.detach(), trained))
        average.swap_out()
        torch.testing.assert_close(layer.weight.detach(), trained)


class Export(Fixture):
    def test_the_graph_and_metadata_follow_the_model_format(self):
        ds = DataSet(self.paper_dir)
        net = TemporalIKNet(ds.input_size, ds.output_size, 2, 12, 0.0, *normalisation(ds))
        layout = {"frameRate": ds.frame_rate, "features": ds.features, "skeleton": ds.skeleton}
        path = os.path.join(self.tmp.name, "m", "model.onnx")
        info = export_model(net, layout, {"epochs": 0}, {"cmu/01_01.bvh cmu", "accad/female1.bvh accad"}, path,
                            reference_x=ds.x)
        model = verify(path, ds.input_size, ds.output_size, 2, 12)
        self.assertEqual(model.opset_import[0].version, 17)
        meta = json.loads({p.key: p.value for p in model.metadata_props}["temporalik"])
        self.assertEqual(meta["format"], "temporalik-model")
        self.assertEqual(meta["formatVersion"], 1)
        self.assertEqual(meta["frameRate"], 50.0)
        self.assertEqual(meta["features"], ds.features)
        self.assertEqual(meta["skeleton"], ds.skeleton)
        self.assertEqual(meta["lstm"], {"layers": 2, "hidden": 12})
        self.assertEqual(meta["normalization"], "baked")
        self.assertEqual(meta["metrics"], {})
        self.assertIn("mocap.cs.cmu.edu", meta["license"])
        self.assertIn("CC BY 3.0", meta["license"])
        self.assertEqual(info["bytes"], os.path.getsize(path))

    def test_the_reference_file_holds_torch_outputs_for_its_inputs(self):
        net = TemporalIKNet(5, 7, 2, 6)
        layout = {"frameRate": 50.0, "features": {"name": "t"}, "skeleton": {}}
        path = os.path.join(self.tmp.name, "r", "model.onnx")
        info = export_model(net, layout, {}, set(), path, reference_x=np.random.rand(40, 5).astype(np.float32))
        ref = read_json(info["reference"])
        t = {k: torch.tensor(v["data"]).reshape(v["shape"]) for k, v in ref["inputs"].items()}
        y, hn, cn = net.eval()(t["x"], t["h0"], t["c0"])
        self.assertEqual(ref["outputs"]["y"]["shape"], [2, 12, 7])
        self.assertEqual(ref["inputs"]["h0"]["shape"], [2, 2, 6])
        self.assertGreater(float(t["h0"][:, 1].abs().max()), 0.0)
        torch.testing.assert_close(torch.tensor(ref["outputs"]["y"]["data"]).reshape(2, 12, 7), y)

    def test_attribution_credits_only_the_libraries_in_the_data(self):
        text, credits = attribution({"cmu-train/01_01.bvh motionbuilder"})
        self.assertEqual([c["id"] for c in credits], ["cmu"])
        self.assertNotIn("ACCAD", text)

    def test_mhad_is_credited_with_its_bsd_notice(self):
        text, credits = attribution({"mhad-train/skl_s01_a01_r01.bvh mhad", "accad-train/b.bvh accad"})
        self.assertEqual([c["id"] for c in credits], ["accad", "mhad"])
        self.assertIn("BSD 2-clause", text)
        self.assertIn("Copyright (c) 2013, Regents of the University of California", text)
        self.assertIn("PURPOSE ARE DISCLAIMED", text)


class Annotation(Fixture):
    @staticmethod
    def figures(joints):
        return {"frames": 100, "meanJointPositionErrorCm": joints, "lowerBodyPositionErrorCm": 2 * joints,
                "hipPositionErrorCm": 1.0, "deviceDistanceCm": {"head": 0.5, "leftHand": 1.25, "rightHand": 1.5},
                "meanEulerErrorDeg": 7.0, "meanGeodesicErrorDeg": 12.0, "jitter": 400.0, "jitterTruth": 300.0,
                "pinnedFraction": {"head": 0.1}}

    def eval_json(self, name, folders):
        path = os.path.join(self.tmp.name, name)
        write_json({"frameRate": 50, "estimators": ["model"], "folders": folders, "motions": []}, path)
        return path

    def test_the_models_figures_of_each_folder_go_into_its_metrics_and_the_graph_is_kept(self):
        net = TemporalIKNet(5, 7, 2, 6)
        layout = {"frameRate": 50.0, "features": {"name": "t"}, "skeleton": {}}
        path = os.path.join(self.tmp.name, "a", "model.onnx")
        export_model(net, layout, {}, set(), path, reference_x=np.random.rand(40, 5).astype(np.float32))
        cmu = self.eval_json("cmu.json", {"cmu-val": {"model": self.figures(10.123456),
                                                      "rest pose": self.figures(30.0)},
                                          "all": {"model": self.figures(10.123456)}})
        accad = self.eval_json("accad.json", {"accad-val": {"model": self.figures(5.5)},
                                              "all": {"model": self.figures(5.5)}})
        out = os.path.join(self.tmp.name, "a", "annotated.onnx")
        r = script("annotate.py", path, cmu, accad, "--out", out)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("wrote the metrics of cmu-val, accad-val", r.stdout)

        before, after = onnx.load(path), onnx.load(out)
        self.assertEqual(before.graph.SerializeToString(), after.graph.SerializeToString())
        meta_before = json.loads(before.metadata_props[0].value)
        meta = json.loads(after.metadata_props[0].value)
        self.assertEqual({k: v for k, v in meta.items() if k != "metrics"},
                         {k: v for k, v in meta_before.items() if k != "metrics"})
        self.assertEqual(sorted(meta["metrics"]), ["accad-val", "cmu-val", "measuredWith"])
        self.assertEqual(meta["metrics"]["cmu-val"]["meanJointPositionErrorCm"], 10.123)
        self.assertEqual(meta["metrics"]["accad-val"]["lowerBodyPositionErrorCm"], 11.0)
        self.assertEqual(meta["metrics"]["cmu-val"]["deviceDistanceCm"]["leftHand"], 1.25)
        self.assertNotIn("pinnedFraction", meta["metrics"]["cmu-val"])

    def test_an_eval_without_the_estimator_or_twice_the_same_folder_is_refused_by_name(self):
        path = self.eval_json("other.json", {"cmu-val": {"rest pose": self.figures(30.0)}})
        with self.assertRaisesRegex(AnnotateError, r"other\.json: folder 'cmu-val' has no estimator 'model'"):
            metrics_from([path])
        same = self.eval_json("same.json", {"cmu-val": {"model": self.figures(1.0)}})
        with self.assertRaisesRegex(AnnotateError, "already given"):
            metrics_from([same, same])
        with self.assertRaisesRegex(AnnotateError, "cannot read an eval.json"):
            metrics_from([os.path.join(self.tmp.name, "missing.json")])


class EndToEnd(Fixture):
    def test_smoke_trains_and_exports(self):
        out = os.path.join(self.tmp.name, "smoke")
        r = script("train.py", "--smoke", "--train", self.paper_dir, "--val", self.paper_dir, "--out", out)
        self.assertEqual(r.returncode, 0, r.stderr)
        for f in ("model.onnx", "model.reference.json", "log.csv", "summary.json", "checkpoint-best.pt"):
            self.assertTrue(os.path.isfile(os.path.join(out, f)), f)
        summary = read_json(os.path.join(out, "summary.json"))
        self.assertEqual(summary["epochs"], configs.SMOKE.max_epochs)
        self.assertIn("paper", summary["losses"]["val"])
        self.assertIn("epoch   1", r.stdout)

    def test_with_weight_averaging_the_best_checkpoint_holds_the_average_and_a_resume_continues_it(self):
        out = os.path.join(self.tmp.name, "ema")
        command = ["--smoke", "--set", "ema=0.9", "--train", self.paper_dir, "--val", self.paper_dir, "--out", out]
        r = script("train.py", *command)
        self.assertEqual(r.returncode, 0, r.stderr)
        last = torch.load(os.path.join(out, "checkpoint-last.pt"))
        self.assertEqual(last["config"]["ema"], 0.9)
        averaged = dict(zip([k for k in last["model"] if k.startswith("core.")], last["average"]["average"]))
        for name, weights in averaged.items():
            torch.testing.assert_close(last["model"][name], weights)
        self.assertTrue(any(not torch.equal(last["trained"][k], v) for k, v in averaged.items()))
        r = script("train.py", *command, "--resume", "--epochs", "3")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("resumed from", r.stdout)
        self.assertEqual(torch.load(os.path.join(out, "checkpoint-last.pt"))["average"]["steps"],
                         3 * last["average"]["steps"] // 2)

    def test_an_untrained_model_is_exported_from_a_layout_alone(self):
        out = os.path.join(self.tmp.name, "untrained", "model.onnx")
        r = script("export_onnx.py", "--untrained", "--layout", os.path.join(self.dir, "dataset.json"),
                   "--hidden", "8", "--out", out)
        self.assertEqual(r.returncode, 0, r.stderr)
        model = verify(out, 35, 129, 2, 8)
        meta = json.loads(model.metadata_props[0].value)
        self.assertTrue(meta["training"]["untrained"])
        self.assertEqual(meta["features"]["name"], "head-aligned")

    def test_a_layout_mismatch_between_train_and_val_is_refused(self):
        r = script("train.py", "--smoke", "--train", self.paper_dir, "--val", self.dir,
                   "--out", os.path.join(self.tmp.name, "mismatch"))
        self.assertNotEqual(r.returncode, 0)
        self.assertIn("differ from the training set", r.stderr)


if __name__ == "__main__":
    unittest.main()
