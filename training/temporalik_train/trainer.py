"""Training loop: windows that never cross a sequence, online x/z translation, validation per held-out set,
early stopping, checkpoints and logs, then ONNX export. Runs alone or under torchrun (gloo + DDP)."""

import csv
import json
import math
import os
import random
import shlex
import sys
import time

import numpy as np
import torch
import torch.distributed as dist
from torch.nn.parallel import DistributedDataParallel
from torch.utils.data import DataLoader, DistributedSampler

from . import configs, init_from_model
from .dataset import DataSet, merged, normalisation
from .model_format import export_model
from .model import TemporalIKNet


class Starts(torch.utils.data.Dataset):
    """Every valid window start row; the sampler shuffles them and the batcher gathers the frames."""

    def __init__(self, starts):
        self.starts = starts

    def __len__(self):
        return len(self.starts)

    def __getitem__(self, i):
        return int(self.starts[i])


class WindowBatcher:
    """Gathers windows of burn-in + loss frames, builds the loss mask and applies the translation augmentation
    (one random x/z offset per window, added to every worldXZ input and output column)."""

    def __init__(self, dataset, burnin, window, translation, rng):
        self.ds, self.burnin, self.total = dataset, burnin, burnin + window
        self.translation = translation if not dataset.world_xz.empty else 0.0
        self.rng = rng
        self.offsets = np.arange(self.total, dtype=np.int64)
        self.starts_sequence = dataset.sequence_start_mask()
        self.row_sequence = dataset.sequence_of_rows() if dataset.bodies is not None else None

    def __call__(self, starts):
        starts = np.asarray(starts, dtype=np.int64)
        rows = starts[:, None] + self.offsets[None, :]
        x = self.ds.x[rows]
        y = self.ds.y[rows]
        mask = np.zeros((len(starts), self.total), dtype=np.float32)
        mask[:, self.burnin:] = 1.0
        # A window that begins a recording starts from zero state exactly as the runtime does: train all of it.
        mask[self.starts_sequence[starts], :] = 1.0
        if self.translation > 0:
            d = self.rng.uniform(-self.translation, self.translation, size=(len(starts), 1, 2)).astype(np.float32)
            wx = self.ds.world_xz
            x[:, :, wx.input[:, 0]] += d[:, :, :1]
            x[:, :, wx.input[:, 1]] += d[:, :, 1:]
            y[:, :, wx.output[:, 0]] += d[:, :, :1]
            y[:, :, wx.output[:, 1]] += d[:, :, 1:]
        bodies = (torch.from_numpy(self.ds.bodies[self.row_sequence[starts]])
                  if self.row_sequence is not None else None)
        return torch.from_numpy(x), torch.from_numpy(y), torch.from_numpy(mask), bodies


def column_weights(features, weights):
    """Per output column loss weight from `{entry name or "kind:K": w}`, rescaled to mean 1 over the pose columns.
    Contact logits weigh 0 here: their loss is the cross-entropy of ContactLoss."""
    w = np.ones(sum(e["size"] for e in features["output"]), dtype=np.float32)
    for e in features["output"]:
        for key in (e["name"], "kind:" + str(e.get("kind", ""))):
            if key in weights:
                w[e["offset"]:e["offset"] + e["size"]] = float(weights[key])
        if e.get("kind") == "contactLogit":
            w[e["offset"]:e["offset"] + e["size"]] = 0.0
    return torch.from_numpy(w / w[w > 0].mean())


def pose_weights(features):
    """1 for every pose column, 0 for contact logits: the plain mean squared error of the pose."""
    return column_weights(features, {})


class ContactLoss:
    """Binary cross-entropy of the contact logits against the builder's 0/1 labels (foot joint planted on the
    floor), positives weighted by `positive_weight`; also the share of frames whose contact is called right."""

    def __init__(self, columns, positive_weight=1.0):
        self.columns = torch.as_tensor(columns, dtype=torch.long)
        self.positive_weight = torch.tensor(float(positive_weight))

    def per_frame(self, pred_n, target_n):
        logits, labels = pred_n[..., self.columns], target_n[..., self.columns]
        bce = torch.nn.functional.binary_cross_entropy_with_logits(
            logits, labels, pos_weight=self.positive_weight, reduction="none").mean(-1)
        right = ((logits > 0).float() == labels).float().mean(-1)
        return bce, right

    def __call__(self, pred_n, target_n, mask):
        bce, _ = self.per_frame(pred_n, target_n)
        return (bce * mask).sum() / mask.sum().clamp_min(1.0)


def cosine_lr(lr, min_lr, fraction):
    """Learning rate annealed from `lr` to `min_lr` over the fraction of the time budget spent (0..1)."""
    f = min(max(fraction, 0.0), 1.0)
    return min_lr + (lr - min_lr) * 0.5 * (1.0 + math.cos(math.pi * f))


def masked_loss(pred, target, mask, weights=None):
    err = (pred - target) ** 2
    err = (err * weights).mean(-1) if weights is not None else err.mean(-1)
    return (err * mask).sum() / mask.sum().clamp_min(1.0)


class PositionLoss:
    """Squared joint position error, mean over joints, in units of `scale` body sizes. Positions come from the data
    set's positionMap (computed by the C# layout) applied to the extended outputs: every `rotation6d` block made
    orthonormal (Gram-Schmidt, as model-format.md decodes it; so the loss cannot be lowered by shrinking the columns
    towards their mean, which the runtime's decode would undo), then each block's third column c = a x b appended."""

    def __init__(self, position_map, y_mean, y_std, scale, features, skeleton=None, joint_weights=None):
        self.map_t = torch.from_numpy(position_map).t().contiguous()   # [F_out, 3 * joints]
        self.y_mean = torch.as_tensor(y_mean)
        self.y_std = torch.as_tensor(y_std)
        self.scale = float(scale)
        blocks = [e["offset"] for e in features["output"] if e.get("kind") == "rotation6d" and e["size"] == 6]
        # Per-sequence skeletons (the data set's bodies): positions by FK from each joint's rotation block instead of
        # the reference skeleton's map. ancestors[j, k] = 1 when bone k (child k of its parent) lies on j's chain.
        self.fk = None
        if skeleton is not None and all(n + ".rotation" in {e["name"] for e in features["output"]}
                                        for n in skeleton["joints"]):
            names, parents = skeleton["joints"], skeleton["parents"]
            offset_of = {e["name"]: e["offset"] for e in features["output"]}
            rotation_block = [blocks.index(offset_of[n + ".rotation"]) for n in names]
            ancestors = np.zeros((len(names), len(names)), dtype=np.float32)
            for j in range(len(names)):
                k = j
                while parents[k] >= 0:
                    ancestors[j, k] = 1.0
                    k = parents[k]
            self.fk = (torch.tensor([rotation_block[max(p, 0)] for p in parents], dtype=torch.long),
                       torch.from_numpy(ancestors), offset_of["Hips.position"])
        w = np.ones(self.map_t.shape[1] // 3, dtype=np.float32)
        for name, value in (joint_weights or {}).items():
            if skeleton is None or name not in skeleton["joints"]:
                raise SystemExit(f"position_weights names joint '{name}', which the data set's skeleton lacks")
            w[skeleton["joints"].index(name)] = float(value)
        self.joint_weights = torch.from_numpy(w / w.mean())
        self.a = torch.tensor([[o, o + 1, o + 2] for o in blocks], dtype=torch.long).reshape(-1)
        self.b = torch.tensor([[o + 3, o + 4, o + 5] for o in blocks], dtype=torch.long).reshape(-1)
        self.blocks = len(blocks)

    def extended(self, yn):
        """The map's input: raw outputs with each 6D block's two columns made orthonormal, then c = a x b of each
        block."""
        y = yn * self.y_std + self.y_mean
        if self.blocks == 0:
            return y
        shape = y.shape[:-1] + (self.blocks, 3)
        a = torch.nn.functional.normalize(y[..., self.a].reshape(shape), dim=-1, eps=1e-8)
        b = y[..., self.b].reshape(shape)
        b = torch.nn.functional.normalize(b - (a * b).sum(-1, keepdim=True) * a, dim=-1, eps=1e-8)
        c = torch.cross(a, b, dim=-1)
        y = y.clone()
        y[..., self.a] = a.reshape(y.shape[:-1] + (-1,))
        y[..., self.b] = b.reshape(y.shape[:-1] + (-1,))
        return torch.cat([y, c.reshape(y.shape[:-1] + (-1,))], dim=-1)

    def positions(self, yn, bodies):
        """Joint positions [batch, seq, joints, 3] of normalised outputs on each window's own skeleton (bodies:
        [batch, joints, 3] rest offsets in body sizes): hips + sum over the chain of R_parent . offset."""
        e = self.extended(yn)
        n = self.blocks
        size = e.shape[-1] - 3 * n
        a = e[..., self.a].reshape(e.shape[:-1] + (n, 3))
        b = e[..., self.b].reshape(e.shape[:-1] + (n, 3))
        c = e[..., size:].reshape(e.shape[:-1] + (n, 3))
        parent_block, ancestors, hips = self.fk
        o = bodies[:, None, :, :]                                   # [batch, 1, joints, 3]
        bones = (o[..., 0:1] * a[..., parent_block, :] + o[..., 1:2] * b[..., parent_block, :]
                 + o[..., 2:3] * c[..., parent_block, :])            # [batch, seq, joints, 3]
        root = e[..., hips:hips + 3].unsqueeze(-2)
        return root + torch.einsum("jk,bskd->bsjd", ancestors, bones)

    def per_frame(self, pred_n, target_n, bodies=None):
        """[batch, seq] mean squared joint distance / scale^2 (joints weighted), and the mean joint distance in body
        sizes."""
        if bodies is not None and self.fk is not None:
            d2 = ((self.positions(pred_n, bodies) - self.positions(target_n, bodies)) ** 2).sum(-1)
        else:
            p = (self.extended(pred_n) - self.extended(target_n)) @ self.map_t
            d2 = (p.reshape(*p.shape[:-1], -1, 3) ** 2).sum(-1)
        return (d2 * self.joint_weights).mean(-1) / self.scale ** 2, (d2 + 1e-12).sqrt().mean(-1)

    def __call__(self, pred_n, target_n, mask, bodies=None):
        err, _ = self.per_frame(pred_n, target_n, bodies)
        return (err * mask).sum() / mask.sum().clamp_min(1.0)


class WeightAverage:
    """Exponential moving average of the weights (Polyak averaging). Small batches make each step's weights noisy;
    their average makes the result depend less on which epoch the criterion picks (training/EXPERIMENTS.md, 0.4.0).
    The average is what validation sees and what is checkpointed and exported: `swap_in()` puts it in place,
    `swap_out()` restores the trained weights. The decay ramps up as (1 + t) / (10 + t) so the first averages are not
    held by the random start."""

    def __init__(self, module, decay):
        self.module, self.decay, self.steps = module, float(decay), 0
        self.average = [p.detach().clone() for p in module.parameters()]

    def update(self):
        self.steps += 1
        d = min(self.decay, (1.0 + self.steps) / (10.0 + self.steps))
        with torch.no_grad():
            for a, p in zip(self.average, self.module.parameters()):
                a.mul_(d).add_(p.detach(), alpha=1.0 - d)

    def swap_in(self):
        """Puts the average in the module's parameters and keeps the trained weights for `swap_out`."""
        params = list(self.module.parameters())
        self._trained = [p.detach().clone() for p in params]
        with torch.no_grad():
            for p, a in zip(params, self.average):
                p.copy_(a)

    def swap_out(self):
        with torch.no_grad():
            for p, t in zip(self.module.parameters(), self._trained):
                p.copy_(t)
        self._trained = None

    def state_dict(self):
        return {"decay": self.decay, "steps": self.steps, "average": [a.clone() for a in self.average]}

    def load_state_dict(self, state):
        self.steps = int(state["steps"])
        for a, saved in zip(self.average, state["average"]):
            a.copy_(saved)


@torch.no_grad()
def validate_windows(net, dataset, cfg, positions=None):
    """Loss on fixed windows (stride = loss window), as training computes it but without augmentation."""
    net.eval()
    starts = dataset.window_starts(cfg.burnin + cfg.window, stride=cfg.window)
    if len(starts) == 0:
        return float("nan")
    batcher = WindowBatcher(dataset, cfg.burnin, cfg.window, 0.0, None)
    pose = pose_weights(dataset.features)
    total, count = 0.0, 0.0
    for i in range(0, len(starts), cfg.batch):
        x, y, m, bodies = batcher(starts[i:i + cfg.batch])
        pred, _, _ = net.core(net.normalise_x(x))
        yn = net.normalise_y(y)
        err = (((pred - yn) ** 2) * pose).mean(-1)
        if positions is not None:
            err = err + cfg.position_loss * positions.per_frame(pred, yn, bodies)[0]
        total += float((err * m).sum())
        count += float(m.sum())
    return total / count


@torch.no_grad()
def validate_sequences(net, dataset, max_batch=64, positions=None, position_weight=0.0):
    """Loss over whole recordings run from zero state, frame after frame: what the runtime does with carried state.
    Sequences are padded at their end (causal, so padding never changes valid outputs). Returns (loss, mean joint
    position error in body sizes); with `positions` the loss includes the weighted position term, without it the
    error is NaN."""
    net.eval()
    order = sorted(range(len(dataset.sequences)), key=lambda i: -dataset.sequences[i][1])
    pose = pose_weights(dataset.features)
    total, count, distance = 0.0, 0, 0.0
    for b in range(0, len(order), max_batch):
        group = [dataset.sequences[i] for i in order[b:b + max_batch]]
        longest = group[0][1]
        x = np.zeros((len(group), longest, dataset.input_size), dtype=np.float32)
        y = np.zeros((len(group), longest, dataset.output_size), dtype=np.float32)
        m = np.zeros((len(group), longest), dtype=np.float32)
        for j, (s, n) in enumerate(group):
            x[j, :n], y[j, :n], m[j, :n] = dataset.x[s:s + n], dataset.y[s:s + n], 1.0
        pred, _, _ = net.core(net.normalise_x(torch.from_numpy(x)))
        yn, mt = net.normalise_y(torch.from_numpy(y)), torch.from_numpy(m)
        err = (((pred - yn) ** 2) * pose).mean(-1)
        bodies = (torch.from_numpy(dataset.bodies[order[b:b + max_batch]])
                  if dataset.bodies is not None else None)
        if positions is not None:
            squared, dist = positions.per_frame(pred, yn, bodies)
            err = err + position_weight * squared
            distance += float((dist * mt).sum())
        total += float((err * mt).sum())
        count += int(m.sum())
    return total / count, (distance / count if positions is not None else math.nan)


def unique_names(datasets):
    names, seen = [], {}
    for d in datasets:
        n = d.name
        seen[n] = seen.get(n, 0) + 1
        names.append(n if seen[n] == 1 else f"{n}-{seen[n]}")
    return names


class Distributed:
    """torchrun sets WORLD_SIZE/RANK; then gradients are averaged by DDP over gloo and rank 0 logs and decides."""

    def __init__(self):
        self.enabled = "WORLD_SIZE" in os.environ
        if self.enabled:
            dist.init_process_group("gloo")
            self.rank, self.world = dist.get_rank(), dist.get_world_size()
        else:
            self.rank, self.world = 0, 1

    @property
    def main(self):
        return self.rank == 0

    def broadcast(self, values):
        t = torch.tensor(values, dtype=torch.float64)
        if self.enabled:
            dist.broadcast(t, 0)
        return t.tolist()

    def mean(self, value):
        t = torch.tensor([value], dtype=torch.float64)
        if self.enabled:
            dist.all_reduce(t)
            t /= self.world
        return float(t[0])

    def close(self):
        if self.enabled:
            dist.barrier()
            dist.destroy_process_group()


def seed_everything(seed):
    random.seed(seed)
    np.random.seed(seed)
    torch.manual_seed(seed)


def config_from(args):
    """The named config with the command line's changes: `--set KEY=VALUE` fields, then the options of their own
    (`--hidden`, `--batch`, ...) over them."""
    options = dict(minutes=args.minutes, max_epochs=args.epochs, patience=args.patience, hidden=args.hidden,
                   layers=args.layers, window=args.window, burnin=args.burnin, batch=args.batch, lr=args.lr)
    changes = configs.parse_overrides(getattr(args, "set", []))
    changes.update({k: v for k, v in options.items() if v is not None})
    cfg = configs.get(args.config, **changes)
    if cfg.lr_schedule not in ("constant", "plateau", "cosine-time"):
        raise SystemExit(f"unknown lr_schedule '{cfg.lr_schedule}' (constant, plateau, cosine-time)")
    return cfg


def selection_set(select_on, val_names):
    """Index of the validation set the criterion is taken from, or None for the mean over all sets. Without a
    choice, a set named like *mhad* (people no training folder holds: what a new user is) is taken when there is
    exactly one; otherwise the mean."""
    if select_on is None:
        new_people = [i for i, n in enumerate(val_names) if "mhad" in n.lower()]
        return new_people[0] if len(new_people) == 1 else None
    if select_on == "mean":
        return None
    if select_on not in val_names:
        raise SystemExit(f"--select-on {select_on}: no such validation set; expected 'mean' or one of "
                         f"{', '.join(val_names) or '(no --val given)'}")
    return val_names.index(select_on)


class TrainingData:
    """The joined training set, the held-out sets (checked to share its layout) and the training windows' starts."""

    def __init__(self, train_dirs, val_dirs, cfg, world, select_on=None):
        self.train = merged([DataSet(d) for d in train_dirs])
        self.val_sets = [DataSet(d) for d in val_dirs]
        self.val_names = unique_names(self.val_sets)
        self.selected = selection_set(select_on, self.val_names)
        for v in self.val_sets:
            if not self.train.same_layout(v):
                raise SystemExit(f"{v.json_path}: its layout, sizes or frame rate differ from the training set's")
        total = cfg.burnin + cfg.window
        self.starts = self.train.window_starts(total)
        if len(self.starts) < cfg.batch * world:
            raise SystemExit(f"{self.train.directory}: only {len(self.starts)} windows of {total} frames fit inside "
                             f"its sequences, fewer than one batch of {cfg.batch} per process")

    def selected_name(self):
        """The validation set that picks the best epoch, or 'mean' (over all sets, or the training loss alone)."""
        return self.val_names[self.selected] if self.selected is not None else "mean"

    def layout(self):
        """What the exported model's metadata copies from the data set."""
        t = self.train
        return {"frameRate": t.frame_rate, "features": t.features, "skeleton": t.skeleton,
                "inputSize": t.input_size, "outputSize": t.output_size}

    def description(self):
        """The folders trained and validated on, for the metadata's `training.data`."""
        return {
            "train": [{"path": d.directory, "sequences": len(d.sequences), "frames": d.frames}
                      for d in getattr(self.train, "parts", [self.train])],
            "val": [{"name": n, "path": d.directory, "sequences": len(d.sequences), "frames": d.frames}
                    for n, d in zip(self.val_names, self.val_sets)],
        }


class Trainer:
    """One training run, stage by stage: the constructor sets up (config, data, network, optimiser, batches, a
    resumed checkpoint); `run` repeats `train_epoch`, `validate`, `record` and `save_checkpoint` until
    `stop_reason` names one, then `export_best` writes the model. Under torchrun every rank trains its shard of the
    windows and rank 0 alone validates, logs, checkpoints, decides when to stop and exports."""

    def __init__(self, args, ddp):
        t_setup = time.time()
        self.args, self.ddp = args, ddp
        self.log = print if ddp.main else (lambda *a, **k: None)
        # --init: fine-tuning a base model, whose shape, layout and normalisation the run keeps.
        self.base = init_from_model.load(args.init) if getattr(args, "init", None) else None
        self.freeze_layers = getattr(args, "freeze_layers", None) or 0
        self.cfg = cfg = config_from(args) if self.base is None else self.base.configure(config_from(args), args)
        seed_everything(args.seed)
        os.makedirs(args.out, exist_ok=True)
        self.data = TrainingData(args.train, args.val, cfg, ddp.world, getattr(args, "select_on", None))
        self._build_network()
        self._build_batches()
        self.history, self.best, self.best_epoch, self.start_epoch, self.elapsed_before = [], math.inf, 0, 1, 0.0
        self.steps_done = 0
        self.ckpt_last = os.path.join(args.out, "checkpoint-last.pt")
        self.ckpt_best = os.path.join(args.out, "checkpoint-best.pt")
        if args.resume and os.path.isfile(self.ckpt_last):
            self._resume()
        self.command = " ".join(shlex.quote(a) for a in [os.path.relpath(sys.argv[0])] + sys.argv[1:])
        self._log_setup(time.time() - t_setup)
        self._open_csv()

    # --- set-up ---

    def _build_network(self):
        """The network with the training set's normalisation, its optimiser, schedule, loss terms and average."""
        cfg, train = self.cfg, self.data.train
        if self.base is not None:
            self.base.check_layout(train)
            self.net = self.base.network(cfg.dropout, self.freeze_layers)
            stats = self.base.normalisation()
            self.log(self.base.describe(cfg, self.freeze_layers))
        else:
            stats = normalisation(train, cfg.translation if not train.world_xz.empty else 0.0)
            self.net = TemporalIKNet(train.input_size, train.output_size, cfg.layers, cfg.hidden, cfg.dropout,
                                     *stats)
        self.model = DistributedDataParallel(self.net.core) if self.ddp.enabled else self.net.core
        self.opt = torch.optim.Adam(self.net.core.parameters(), lr=cfg.lr, weight_decay=cfg.weight_decay)
        self.sched = (torch.optim.lr_scheduler.ReduceLROnPlateau(self.opt, factor=0.5, patience=cfg.plateau_patience,
                                                                 min_lr=cfg.min_lr)
                      if cfg.lr_schedule == "plateau" else None)
        self.weights = column_weights(train.features, cfg.loss_weights) if cfg.loss_weights else None
        self.positions = None
        if cfg.position_loss > 0:
            if train.position_map is None:
                raise SystemExit(f"{train.json_path}: position_loss needs a positionMap (a head-aligned data set built "
                                 "by `temporalik dataset build` of this version)")
            self.positions = PositionLoss(train.position_map, stats[2], stats[3], cfg.position_scale, train.features,
                                          train.skeleton, cfg.position_weights)
        self.contacts = (ContactLoss(train.contact_columns, cfg.contact_positive_weight)
                         if len(train.contact_columns) and cfg.contact_loss > 0 else None)
        if self.weights is None and len(train.contact_columns):
            self.weights = pose_weights(train.features)

    def _build_batches(self):
        """This rank's shuffled windows, the batcher that gathers and augments them, and the input noise."""
        cfg, args, ddp, train = self.cfg, self.args, self.ddp, self.data.train
        starts = Starts(self.data.starts)
        self.sampler = DistributedSampler(starts, num_replicas=ddp.world, rank=ddp.rank, shuffle=True,
                                          seed=args.seed, drop_last=True)
        self.batcher = WindowBatcher(train, cfg.burnin, cfg.window, cfg.translation,
                                     np.random.default_rng(args.seed + 1000 * ddp.rank))
        self.loader = DataLoader(starts, batch_size=cfg.batch, sampler=self.sampler, collate_fn=self.batcher,
                                 drop_last=True)
        windows_per_epoch = cfg.epoch_fraction * train.frames / cfg.window
        self.steps = max(1, min(len(self.loader), int(windows_per_epoch // (cfg.batch * ddp.world))))
        self.noise_gen = torch.Generator().manual_seed(args.seed + 7 + ddp.rank)
        self.average = WeightAverage(self.net.core, cfg.ema) if cfg.ema > 0 else None

    def _resume(self):
        state = torch.load(self.ckpt_last)
        # With weight averaging "model" holds the average; the weights being trained are kept beside it.
        self.net.load_state_dict(state.get("trained", state["model"]))
        if self.average is not None and state.get("average"):
            self.average.load_state_dict(state["average"])
        self.opt.load_state_dict(state["optimizer"])
        if self.sched is not None and state.get("scheduler"):
            self.sched.load_state_dict(state["scheduler"])
        self.history, self.best, self.best_epoch = state["history"], state["best"], state["best_epoch"]
        self.start_epoch, self.elapsed_before = state["epoch"] + 1, state["seconds"]
        self.log(f"resumed from {self.ckpt_last} at epoch {state['epoch']}")

    def _log_setup(self, seconds):
        cfg, train = self.cfg, self.data.train
        translation = self.batcher.translation
        self.log(f"config {cfg.name}: {cfg.layers}x{cfg.hidden} LSTM, {self.net.parameter_count()} parameters; "
                 f"windows {cfg.burnin}+{cfg.window} frames, batch {cfg.batch}, {self.steps} steps/epoch over "
                 f"{len(self.data.starts)} window starts; train {train.frames} frames in {len(train.sequences)} "
                 f"sequences; x/z translation {'±%g' % translation if translation else 'off'}; "
                 f"threads {torch.get_num_threads()}, world {self.ddp.world}; setup {seconds:.1f} s; "
                 f"best epoch selected on {self.data.selected_name()}", flush=True)

    def _open_csv(self):
        """log.csv's columns; a new file with its header unless a resumed run appends to its own."""
        per_set = ("windows", "sequences") + (("positions",) if self.positions else ())
        self.csv_path = os.path.join(self.args.out, "log.csv")
        self.fields = (["epoch", "seconds", "val_seconds", "elapsed", "lr", "train"]
                       + [f"{n}/{k}" for n in self.data.val_names for k in per_set] + ["val"])
        if self.ddp.main and not (self.args.resume and os.path.isfile(self.csv_path)):
            with open(self.csv_path, "w", newline="") as f:
                csv.writer(f).writerow(self.fields)

    # --- one epoch ---

    def run(self):
        """Trains until early stopping, the time budget or the last epoch, then exports; the summary on rank 0."""
        cfg, ddp = self.cfg, self.ddp
        budget = cfg.minutes * 60.0
        t0 = time.time() - self.elapsed_before
        epoch, stop_reason = self.start_epoch - 1, "max epochs"
        for epoch in range(self.start_epoch, cfg.max_epochs + 1):
            t_epoch = time.time()
            row = {"epoch": epoch, "train": self.train_epoch(epoch), "lr": self.opt.param_groups[0]["lr"]}
            t_val = time.time()
            # Validated, checkpointed and (from the best checkpoint) exported: the averaged weights when averaging.
            # Only rank 0 checkpoints, so only it keeps a copy of the trained weights for the checkpoint.
            trained = ({k: v.clone() for k, v in self.net.state_dict().items()}
                       if self.average is not None and ddp.main else None)
            if self.average is not None:
                self.average.swap_in()
            criterion, stop = math.nan, 0.0
            if ddp.main:
                criterion = self.validate(row)
                epoch_seconds = time.time() - t_epoch
                elapsed = time.time() - t0
                improved = self.record(row, criterion, epoch_seconds, time.time() - t_val, elapsed)
                self.save_checkpoint(epoch, elapsed, trained, improved)
                reason = self.stop_reason(epoch, elapsed, epoch_seconds, budget)
                if reason:
                    stop, stop_reason = 1.0, reason
            else:
                elapsed = time.time() - t0
            if self.average is not None:
                self.average.swap_out()
            stop, criterion, elapsed = ddp.broadcast([stop, criterion, elapsed])
            self.adjust_learning_rate(criterion, elapsed / budget)
            if stop:
                break
        # Every rank says what it did, so a distributed run shows that each one trained (rank 0 exports after).
        print(f"rank {ddp.rank} of {ddp.world}: {self.steps_done} optimiser steps on its shard of "
              f"{len(self.sampler)} windows", flush=True)
        return self.export_best(epoch, stop_reason, time.time() - t0) if ddp.main else None

    def train_epoch(self, epoch):
        """One epoch of optimiser steps on this rank's windows; the training loss, averaged over the ranks."""
        cfg, net = self.cfg, self.net
        self.model.train()
        self.sampler.set_epoch(epoch)
        loss_sum, n = 0.0, 0
        for i, (x, y, m, bodies) in enumerate(self.loader):
            if i >= self.steps:
                break
            xn = net.normalise_x(x)
            if cfg.input_noise > 0:
                xn = xn + cfg.input_noise * torch.randn(xn.shape, generator=self.noise_gen)
            pred, _, _ = self.model(xn)
            yn = net.normalise_y(y)
            loss = masked_loss(pred, yn, m, self.weights)
            if self.positions is not None:
                loss = loss + cfg.position_loss * self.positions(pred, yn, m, bodies)
            if self.contacts is not None:
                loss = loss + cfg.contact_loss * self.contacts(pred, yn, m)
            self.opt.zero_grad(set_to_none=True)
            loss.backward()
            if cfg.grad_clip > 0:
                torch.nn.utils.clip_grad_norm_(net.core.parameters(), cfg.grad_clip)
            self.opt.step()
            if self.average is not None:
                self.average.update()
            loss_sum += float(loss)
            n += 1
        self.steps_done += n
        return self.ddp.mean(loss_sum / n)

    # --- validation ---

    def validate(self, row):
        """Scores every held-out set, windowed and as whole recordings, into `row`; returns the early-stopping
        criterion: the selected set's whole-recording loss (`--select-on`), or their mean over the sets (the
        training loss when there are none)."""
        seq_losses = []
        for name, v in zip(self.data.val_names, self.data.val_sets):
            row[f"{name}/windows"] = validate_windows(self.net, v, self.cfg, self.positions)
            row[f"{name}/sequences"], distance = validate_sequences(
                self.net, v, positions=self.positions, position_weight=self.cfg.position_loss)
            if self.positions is not None:
                row[f"{name}/positions"] = distance
            seq_losses.append(row[f"{name}/sequences"])
        if not seq_losses:
            return row["train"]
        return float(seq_losses[self.data.selected] if self.data.selected is not None else np.mean(seq_losses))

    def record(self, row, criterion, epoch_seconds, val_seconds, elapsed):
        """Keeps the best criterion, appends the epoch to the history and log.csv and prints its line; whether it
        improved on the best."""
        improved = criterion < self.best
        if improved:
            self.best, self.best_epoch = criterion, row["epoch"]
        row.update(seconds=round(epoch_seconds, 2), val_seconds=round(val_seconds, 2), elapsed=round(elapsed, 1),
                   val=criterion)
        self.history.append(row)
        with open(self.csv_path, "a", newline="") as f:
            csv.writer(f).writerow([f"{row[k]:.6g}" if isinstance(row[k], float) else row[k] for k in self.fields])
        positions = self.positions is not None
        vals = "  ".join(f"{nm} {row[nm + '/windows']:.4f}/{row[nm + '/sequences']:.4f}"
                         + (f" ({100 * row[nm + '/positions']:.2f}% of body)" if positions else "")
                         for nm in self.data.val_names)
        self.log(f"epoch {row['epoch']:3d}  train {row['train']:.4f}  val(win/seq) {vals}  lr {row['lr']:.2g}  "
                 f"{epoch_seconds:5.1f} s (val {val_seconds:.1f})  total {elapsed / 60:5.1f} min"
                 f"{'  *' if improved else ''}", flush=True)
        return improved

    # --- checkpoints and early stopping ---

    def layout(self):
        """What the checkpoints and the exported metadata copy: the data set's, or when fine-tuning the base model's
        (the same features; its reference skeleton)."""
        return self.data.layout() if self.base is None else self.base.layout_for(self.data.layout())

    def save_checkpoint(self, epoch, elapsed, trained, improved):
        """checkpoint-last.pt every epoch and checkpoint-best.pt when the criterion improved: the network (the
        average when averaging, with the trained weights beside it), optimiser, schedule, history and layout."""
        state = {"model": self.net.state_dict(), "optimizer": self.opt.state_dict(),
                 "scheduler": self.sched.state_dict() if self.sched is not None else None,
                 "epoch": epoch, "best": self.best, "best_epoch": self.best_epoch, "history": self.history,
                 "seconds": elapsed, "config": self.cfg.to_dict(), "hyper": self.net.hyperparameters(),
                 "layout": self.layout()}
        if self.average is not None:
            state.update(trained=trained, average=self.average.state_dict())
        if self.base is not None:
            state["fineTunedFrom"] = self.base.record(self.freeze_layers)
        torch.save(state, self.ckpt_last)
        if improved:
            torch.save(state, self.ckpt_best)

    def stop_reason(self, epoch, elapsed, epoch_seconds, budget):
        """Why training stops after this epoch (patience spent, or another epoch would overrun the time budget);
        None to go on."""
        if epoch - self.best_epoch >= self.cfg.patience:
            return f"no better validation loss for {self.cfg.patience} epochs"
        if elapsed + epoch_seconds > budget:
            return f"time budget of {self.cfg.minutes:g} min"
        return None

    def adjust_learning_rate(self, criterion, budget_fraction):
        """The schedule's step after an epoch, on every rank alike: a plateau on the criterion halves the rate;
        `cosine-time` sets it from the fraction of the time budget spent."""
        if self.sched is not None:
            self.sched.step(criterion)
        elif self.cfg.lr_schedule == "cosine-time":
            for group in self.opt.param_groups:
                group["lr"] = cosine_lr(self.cfg.lr, self.cfg.min_lr, budget_fraction)

    # --- export ---

    def export_best(self, epoch, stop_reason, seconds):
        """Loads the best checkpoint, adds the run's `training` record to it and exports RUN/model.onnx (with its
        reference file) and summary.json; returns the summary."""
        cfg, net, positions = self.cfg, self.net, self.positions
        state = torch.load(self.ckpt_best)
        net.load_state_dict(state["model"])
        best_row = next(r for r in self.history if r["epoch"] == self.best_epoch)
        training = {
            "data": self.data.description(),
            "command": self.command,
            "config": cfg.to_dict(),
            "epochs": epoch,
            "bestEpoch": self.best_epoch,
            "selectedOn": self.data.selected_name(),
            "stopped": stop_reason,
            "losses": {
                "space": "mean squared error of the normalised output encoding"
                         + (f", plus {cfg.position_loss:g} x mean squared joint position error in units of "
                            f"{cfg.position_scale:g} body sizes" if positions else ""),
                "train": best_row["train"],
                "val": {nm: dict({"windows": best_row[nm + "/windows"], "sequences": best_row[nm + "/sequences"]},
                                 **({"positionError": best_row[nm + "/positions"]} if positions else {}))
                        for nm in self.data.val_names},
            },
            "seconds": round(seconds, 1),
            "seed": self.args.seed,
            "threads": torch.get_num_threads(),
            "worldSize": self.ddp.world,
            "torch": torch.__version__,
            "parameters": net.parameter_count(),
        }
        if self.base is not None:
            training["fineTunedFrom"] = self.base.record(self.freeze_layers)
        state["training"] = training
        torch.save(state, self.ckpt_best)
        onnx_path = os.path.join(self.args.out, "model.onnx")
        reference = self.data.val_sets[0] if self.data.val_sets else self.data.train
        # A fine-tuned model's weights also come from its base model's data: both are credited.
        sources = self.data.train.libraries() | init_from_model.sources_of(training)
        export_info = export_model(net, self.layout(), training, sources, onnx_path, reference_x=reference.x)
        summary = dict(training, model=onnx_path, onnxBytes=export_info["bytes"])
        with open(os.path.join(self.args.out, "summary.json"), "w") as f:
            json.dump(summary, f, indent=2)
        self.log(f"stopped after epoch {epoch} ({stop_reason}); best epoch {self.best_epoch}, val {self.best:.4f}; "
                 f"{seconds / 60:.1f} min; exported {onnx_path} ({export_info['bytes']} bytes, "
                 f"{net.parameter_count()} parameters)", flush=True)
        return summary


def train(args):
    """Runs one training per the parsed command line (see train.py); returns the summary dict on rank 0."""
    ddp = Distributed()
    summary = Trainer(args, ddp).run()
    ddp.close()
    return summary
