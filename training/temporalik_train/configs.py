"""Named training configurations. `baseline` is the report's; `default` is what measured best within the time budget
(the runs that chose each of its fields: training/EXPERIMENTS.md)."""

import dataclasses
import json


@dataclasses.dataclass
class Config:
    name: str
    layers: int = 2
    hidden: int = 64
    dropout: float = 0.2
    window: int = 32            # frames of a window that carry loss
    burnin: int = 0             # frames run before them, from zero state, without loss
    batch: int = 512
    lr: float = 1e-3
    lr_schedule: str = "constant"   # "constant", "plateau" (halve on a validation plateau), or "cosine-time"
    #                                 (cosine from lr to min_lr over the time budget, set after every epoch)
    plateau_patience: int = 3
    min_lr: float = 3e-5
    weight_decay: float = 0.0
    grad_clip: float = 0.0      # max gradient norm; 0 = none
    input_noise: float = 0.0    # std of gaussian noise on normalised inputs
    translation: float = 2.0    # online x/z shift, uniform in [-t, t] (units of the worldXZ columns)
    loss_weights: dict = dataclasses.field(default_factory=dict)  # output entry name or "kind:K" -> weight
    position_loss: float = 0.0  # weight of the joint position loss (needs the data set's positionMap); 0 = off
    position_scale: float = 0.05  # body sizes that count as one unit of position error (0.05: ~8 cm)
    position_weights: dict = dataclasses.field(default_factory=dict)  # joint name -> weight in the position loss
    contact_loss: float = 0.0   # weight of the foot contact cross-entropy (data sets with contact logits); 0 = off
    contact_positive_weight: float = 1.0  # weight of planted frames against lifted ones in that cross-entropy
    patience: int = 10          # early stopping: epochs without a better validation loss
    max_epochs: int = 1000
    minutes: float = 25.0       # training wall-clock budget (export and loading excluded)
    epoch_fraction: float = 1.0  # windows per epoch = fraction * training frames / window
    ema: float = 0.0            # decay per step of an exponential moving average of the weights, which are then the
    #                             ones validated, checkpointed and exported; 0 = off (the last step's weights)

    def to_dict(self):
        return dataclasses.asdict(self)


BASELINE = Config(name="baseline")

# Chosen by measurement on the real data set (training/EXPERIMENTS.md). The shipped model is this config on
# `dataset build ... --yaw-copies 4 --mirror --speed 0.8:1.25` data (the position loss needs its positionMap).
DEFAULT = Config(
    name="default",
    # 2 x 192 since 0.4.0 (2 x 128 until 0.3.0, now shipped as temporalik-fast.onnx): more accurate on both held-out
    # sets, for a dearer model step at run time.
    hidden=192,
    dropout=0.2,
    # Smaller batches: on a CPU a step costs far less than in proportion to its batch, and the time budget is
    # step-bound, so more, smaller steps learn more in it (0.3.0).
    batch=128,
    lr=2e-3,
    lr_schedule="cosine-time",
    grad_clip=1.0,
    input_noise=0.02,
    # The hips carry every joint and the thighs and shins the feet: their rotations weigh more.
    loss_weights={"Hips.position": 3, "Hips.rotation": 3, "LeftUpLeg.rotation": 2, "RightUpLeg.rotation": 2,
                  "LeftLeg.rotation": 2, "RightLeg.rotation": 2},
    position_loss=1.0,
    # The devices' joints weigh more in the position loss, so the raw network already puts the head and hands near
    # their devices (0.6.0); with the data set's per-sequence bodies the positions are each body's own.
    position_weights={"Head": 3, "LeftHand": 3, "RightHand": 3},
    # Foot contact logits (head-aligned version 2 data sets): their cross-entropy beside the pose loss.
    contact_loss=0.5,
    minutes=26.0,
    # The average of the last few hundred steps' weights: as good as the best epoch at the last one, so the result
    # depends less on which epoch the noisy cmu-val criterion picks.
    ema=0.999,
)

# A few seconds end to end, for CI: proves the pipeline, not the model.
SMOKE = Config(
    name="smoke",
    hidden=16,
    dropout=0.0,
    window=16,
    batch=32,
    patience=100,
    max_epochs=2,
    minutes=0.25,
    epoch_fraction=0.5,
)

CONFIGS = {c.name: c for c in (BASELINE, DEFAULT, SMOKE)}


def get(name, **overrides):
    if name not in CONFIGS:
        raise ValueError(f"unknown config '{name}' (known: {', '.join(CONFIGS)})")
    return dataclasses.replace(CONFIGS[name], **{k: v for k, v in overrides.items() if v is not None})


def parse_overrides(items):
    """`KEY=VALUE` strings (VALUE as JSON, else a plain string) for fields of Config."""
    fields = {f.name: f.type for f in dataclasses.fields(Config)}
    out = {}
    for item in items:
        key, sep, value = item.partition("=")
        if not sep or key not in fields or key == "name":
            known = ", ".join(k for k in fields if k != "name")
            raise SystemExit(f"--set {item}: expected KEY=VALUE with KEY one of {known}")
        try:
            out[key] = json.loads(value)
        except json.JSONDecodeError:
            out[key] = value
    return out
