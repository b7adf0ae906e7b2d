"""Reads a data set written by `temporalik dataset build` (x.npy, y.npy, dataset.json) and cuts it into windows.

Python computes no features: it trusts the layout in dataset.json and only checks that the arrays agree with it.
"""

import json
import os

import numpy as np


class DataSetError(Exception):
    """A data set folder that cannot be used, with the file and what was expected."""


class WorldXZ:
    """Column pairs (x, z) of world floor positions, shifted together by the translation augmentation."""

    def __init__(self, input_pairs, output_pairs):
        self.input = np.asarray(input_pairs, dtype=np.int64).reshape(-1, 2)
        self.output = np.asarray(output_pairs, dtype=np.int64).reshape(-1, 2)

    @property
    def empty(self):
        return len(self.input) == 0 and len(self.output) == 0

    @staticmethod
    def parse(value, input_size, output_size, where):
        """Accepts `[]`, or `{"input": ..., "output": ...}` where each side is a list of [x, z] pairs,
        a flat list alternating x, z, or `{"x": [...], "z": [...]}`."""
        if value is None or value == [] or value == {}:
            return WorldXZ([], [])
        if not isinstance(value, dict):
            raise DataSetError(f"{where}: features.worldXZ must be [] or an object with 'input' and 'output' "
                               f"column lists, got {json.dumps(value)[:80]}")

        def side(name, size):
            v = value.get(name, [])
            if isinstance(v, dict):
                xs, zs = v.get("x", []), v.get("z", [])
                if len(xs) != len(zs):
                    raise DataSetError(f"{where}: features.worldXZ.{name} has {len(xs)} x and {len(zs)} z columns")
                pairs = list(zip(xs, zs))
            elif all(isinstance(p, list) for p in v):
                if any(len(p) != 2 for p in v):
                    raise DataSetError(f"{where}: features.worldXZ.{name} must hold [x, z] column pairs")
                pairs = [tuple(p) for p in v]
            else:
                if len(v) % 2:
                    raise DataSetError(f"{where}: features.worldXZ.{name} is a flat list of odd length {len(v)}; "
                                       "expected x, z column pairs")
                pairs = list(zip(v[0::2], v[1::2]))
            for x, z in pairs:
                for c in (x, z):
                    if not isinstance(c, int) or not 0 <= c < size:
                        raise DataSetError(f"{where}: features.worldXZ.{name} column {c!r} is outside 0..{size - 1}")
            return pairs

        return WorldXZ(side("input", input_size), side("output", output_size))


class DataSet:
    """One data set folder in memory: raw x [frames, F_in], y [frames, F_out], the description and its sequences."""

    def __init__(self, directory):
        self.directory = os.path.abspath(directory)
        path = os.path.join(self.directory, "dataset.json")
        if not os.path.isfile(path):
            raise DataSetError(f"{path}: not found (expected a folder written by `temporalik dataset build`)")
        with open(path, "r", encoding="utf-8") as f:
            try:
                self.description = json.load(f)
            except json.JSONDecodeError as e:
                raise DataSetError(f"{path}: line {e.lineno} column {e.colno}: {e.msg}") from None
        d = self.description
        self.json_path = path
        for key in ("formatVersion", "frameRate", "inputSize", "outputSize", "features", "skeleton", "sequences"):
            if key not in d:
                raise DataSetError(f"{path}: missing key '{key}'")
        if d["formatVersion"] != 1:
            raise DataSetError(f"{path}: formatVersion {d['formatVersion']} is not supported (expected 1)")
        self.frame_rate = float(d["frameRate"])
        self.input_size = int(d["inputSize"])
        self.output_size = int(d["outputSize"])
        self.features = d["features"]
        self.skeleton = d["skeleton"]
        self._check_layout()
        self.world_xz = WorldXZ.parse(self.features.get("worldXZ"), self.input_size, self.output_size, path)

        files = d.get("files", {}) or {}
        self.x = self._load_array(files.get("x", "x.npy"), self.input_size, "inputSize")
        self.y = self._load_array(files.get("y", "y.npy"), self.output_size, "outputSize")
        if len(self.x) != len(self.y):
            raise DataSetError(f"{self.directory}: x.npy has {len(self.x)} frames but y.npy has {len(self.y)}")
        self.sequences = self._check_sequences(d["sequences"])
        self.position_map = self._position_map(d.get("positionMap"))
        self.bodies = self._bodies(files.get("bodies"))
        self.contact_columns = np.array([e["offset"] for e in self.features["output"]
                                         if e.get("kind") == "contactLogit"], dtype=np.int64)

    def _bodies(self, relative):
        """Rest offsets of each sequence's own skeleton in its body sizes, [sequences, joints, 3], or None."""
        if relative is None:
            return None
        path = os.path.join(self.directory, relative)
        if not os.path.isfile(path):
            raise DataSetError(f"{self.json_path}: files.bodies names {relative}, which is not in {self.directory}")
        a = np.load(path, mmap_mode=None)
        joints = len(self.skeleton["joints"])
        if a.ndim != 2 or a.shape != (len(self.sequences), 3 * joints):
            raise DataSetError(f"{path}: shape {a.shape}; expected ({len(self.sequences)}, {3 * joints}) "
                               "(one row of rest offsets per sequence)")
        return np.ascontiguousarray(a.reshape(len(self.sequences), joints, 3), dtype=np.float32)

    def sequence_of_rows(self):
        """Index of the sequence each row belongs to."""
        return np.repeat(np.arange(len(self.sequences), dtype=np.int64), [n for _, n in self.sequences])

    @property
    def frames(self):
        return len(self.x)

    @property
    def name(self):
        return os.path.basename(self.directory.rstrip("/"))

    def _check_layout(self):
        for side, size in (("input", self.input_size), ("output", self.output_size)):
            entries = self.features.get(side)
            if not isinstance(entries, list) or not entries:
                raise DataSetError(f"{self.json_path}: features.{side} must be a non-empty list")
            end = 0
            for e in entries:
                for k in ("name", "offset", "size"):
                    if k not in e:
                        raise DataSetError(f"{self.json_path}: features.{side} entry {e} lacks '{k}'")
                if e["offset"] != end:
                    raise DataSetError(f"{self.json_path}: features.{side} entry '{e['name']}' starts at column "
                                       f"{e['offset']}, expected {end} (entries must be contiguous, in order)")
                end += e["size"]
            if end != size:
                raise DataSetError(f"{self.json_path}: features.{side} covers {end} columns but "
                                   f"{side}Size is {size}")

    def _position_map(self, value):
        """The C# builder's linear map from outputs to joint positions (dense [rows, outputSize]), or None."""
        if value is None:
            return None
        where = f"{self.json_path}: positionMap"
        try:
            rows, cols = (int(v) for v in value["shape"])
            r, c, v = (np.asarray(value[k]) for k in ("rows", "columns", "values"))
        except (KeyError, TypeError, ValueError) as e:
            raise DataSetError(f"{where} must hold shape [rows, columns] and equal-length rows, columns, values "
                               f"({e})") from None
        blocks = sum(1 for e in self.features["output"] if e.get("kind") == "rotation6d" and e.get("size") == 6)
        width = self.output_size + 3 * blocks
        if cols != width or rows % 3 or not (len(r) == len(c) == len(v)):
            raise DataSetError(f"{where}: shape {[rows, cols]} with {len(r)}/{len(c)}/{len(v)} entries; expected "
                               f"[3 x joints, {width}] (the outputs and c = a x b of each of the {blocks} rotation6d "
                               "blocks) and as many rows, columns and values")
        if len(r) and (r.min() < 0 or r.max() >= rows or c.min() < 0 or c.max() >= cols):
            raise DataSetError(f"{where}: an entry lies outside the shape {[rows, cols]}")
        m = np.zeros((rows, cols), dtype=np.float32)
        np.add.at(m, (r.astype(np.int64), c.astype(np.int64)), v.astype(np.float32))
        return m

    def _load_array(self, relative, columns, size_key):
        path = os.path.join(self.directory, relative)
        if not os.path.isfile(path):
            raise DataSetError(f"{path}: not found")
        try:
            a = np.load(path, allow_pickle=False)
        except ValueError as e:
            raise DataSetError(f"{path}: not a NumPy array file ({e})") from None
        if a.dtype != np.float32:
            raise DataSetError(f"{path}: dtype {a.dtype}, expected float32")
        if a.ndim != 2 or a.shape[1] != columns:
            raise DataSetError(f"{path}: shape {a.shape}, expected [frames, {columns}] ({size_key})")
        bad = ~np.isfinite(a)
        if bad.any():
            row, col = np.argwhere(bad)[0]
            raise DataSetError(f"{path}: {int(bad.sum())} non-finite values, first at row {row} column {col}")
        return np.ascontiguousarray(a)

    def _check_sequences(self, sequences):
        out = []
        expected = 0
        for i, s in enumerate(sequences):
            start, length = int(s["start"]), int(s["length"])
            if start != expected or length <= 0:
                raise DataSetError(f"{self.json_path}: sequences[{i}] ({s.get('source', '?')}) starts at row {start} "
                                   f"with length {length}; expected start {expected} and a positive length "
                                   "(sequences are contiguous, in row order)")
            expected = start + length
            out.append((start, length))
        if expected != self.frames:
            raise DataSetError(f"{self.json_path}: sequences cover {expected} rows but the arrays have {self.frames}")
        return out

    def window_starts(self, total, stride=1):
        """Start rows of every window of `total` frames that stays inside one sequence (every `stride` frames)."""
        starts = [np.arange(s, s + n - total + 1, stride, dtype=np.int64)
                  for s, n in self.sequences if n >= total]
        return np.concatenate(starts) if starts else np.zeros(0, dtype=np.int64)

    def sequence_start_mask(self):
        """Boolean per row: True where a sequence begins (the runtime's state is zero there)."""
        m = np.zeros(self.frames, dtype=bool)
        for s, _ in self.sequences:
            m[s] = True
        return m

    def libraries(self):
        """Lower-case source and rig names of the sequences, for licence attribution."""
        return {f"{s.get('source', '')} {s.get('rig', '')}".lower() for s in self.description["sequences"]}

    def same_layout(self, other):
        return (self.features == other.features and self.input_size == other.input_size
                and self.output_size == other.output_size and self.frame_rate == other.frame_rate)


def load_layout(path):
    """The description alone (for an untrained export): dataset.json or a folder holding it."""
    if os.path.isdir(path):
        path = os.path.join(path, "dataset.json")
    with open(path, "r", encoding="utf-8") as f:
        d = json.load(f)
    for key in ("frameRate", "inputSize", "outputSize", "features", "skeleton"):
        if key not in d:
            raise DataSetError(f"{path}: missing key '{key}'")
    return d


def normalisation(dataset, world_xz_range=0.0, floor=1e-3):
    """Mean and std of x and y over the training rows. Columns shifted by the translation augmentation get the
    spread of that augmentation added (uniform in [-r, r] has variance r^2 / 3), so the network sees unit scale."""
    x_mean = dataset.x.mean(axis=0, dtype=np.float64)
    x_var = dataset.x.var(axis=0, dtype=np.float64)
    y_mean = dataset.y.mean(axis=0, dtype=np.float64)
    y_var = dataset.y.var(axis=0, dtype=np.float64)
    if world_xz_range > 0:
        extra = world_xz_range ** 2 / 3.0
        x_var[dataset.world_xz.input.ravel()] += extra
        y_var[dataset.world_xz.output.ravel()] += extra
    # Contact logits are trained by cross-entropy on 0/1 labels: the network's column is the logit itself.
    contacts = getattr(dataset, "contact_columns", np.zeros(0, dtype=np.int64))
    y_mean[contacts] = 0.0
    y_var[contacts] = 1.0
    f = lambda v: np.maximum(np.sqrt(v), floor).astype(np.float32)
    return x_mean.astype(np.float32), f(x_var), y_mean.astype(np.float32), f(y_var)


def merged(datasets):
    """Several data set folders of one layout, as one (sequences keep their boundaries)."""
    if len(datasets) == 1:
        return datasets[0]
    first = datasets[0]
    for d in datasets[1:]:
        if not first.same_layout(d):
            raise DataSetError(f"{d.json_path}: its layout, sizes or frame rate differ from {first.json_path}")
    m = object.__new__(DataSet)
    m.__dict__.update(first.__dict__)
    m.directory = "+".join(d.directory for d in datasets)
    m.x = np.concatenate([d.x for d in datasets])
    m.y = np.concatenate([d.y for d in datasets])
    m.bodies = (np.concatenate([d.bodies for d in datasets])
                if all(d.bodies is not None for d in datasets) else None)
    m.sequences, offset = [], 0
    for d in datasets:
        m.sequences += [(s + offset, n) for s, n in d.sequences]
        offset += d.frames
    m.description = dict(first.description)
    m.description["sequences"] = [s for d in datasets for s in d.description["sequences"]]
    m.parts = datasets
    return m
