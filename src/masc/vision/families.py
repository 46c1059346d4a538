"""Families of backgrounds and airframes, and the split between training and held-out families.

A figure measured on frames from the generator the classifier was trained on says little about frames it has
never seen. The evaluation therefore splits by *family*, not by frame: a classifier is trained on some
background families (:data:`masc.vision.scenes.BACKGROUNDS`) and some airframes
(:data:`masc.vision.synth.DESIGNS`), and evaluated on frames whose background family **and** airframe were
both held out of its training (seeds unused as well). The in-family figures (training families, new seeds)
are reported beside them; the gap between the two is the generalisation the split measures.

This is a stand-in for an independent generator: the held-out families are drawn by the same code with
other shapes (a high treeline, a low sun with hills; quad plus and hexa airframes), so they share its
rendering (wire-model drones, value-noise clouds, the imaging model). They measure generalisation across
families, not across renderers.

======================  ==========================================  ===========================
split                   backgrounds                                 airframes
======================  ==========================================  ===========================
``outdoor`` training    outdoor, sky, cloudy, urban                 quad_x, quad_h, octo
``outdoor`` held out    treeline, dusk                              quad_plus, hexa
``sky`` training        sky, cloudy                                 quad_x, quad_h, octo
``sky`` held out        dusk                                        quad_plus, hexa
======================  ==========================================  ===========================
"""

from __future__ import annotations

from dataclasses import dataclass

from masc.vision.scenes import BACKGROUNDS
from masc.vision.synth import DESIGNS


@dataclass(frozen=True)
class Split:
    """Which families train a classifier and which are held out to evaluate it."""

    train_backgrounds: tuple[str, ...]
    train_airframes: tuple[str, ...]
    held_out_backgrounds: tuple[str, ...]
    held_out_airframes: tuple[str, ...]

    def __post_init__(self) -> None:
        for name, kinds, known in (
            ("train_backgrounds", self.train_backgrounds, BACKGROUNDS),
            ("held_out_backgrounds", self.held_out_backgrounds, BACKGROUNDS),
            ("train_airframes", self.train_airframes, tuple(DESIGNS)),
            ("held_out_airframes", self.held_out_airframes, tuple(DESIGNS)),
        ):
            bad = [k for k in kinds if k not in known]
            if bad or not kinds:
                raise ValueError(f"{name}: families must be among {known}, got {kinds!r}")
        if set(self.train_backgrounds) & set(self.held_out_backgrounds):
            raise ValueError("a background family cannot both train and be held out")
        if set(self.train_airframes) & set(self.held_out_airframes):
            raise ValueError("an airframe cannot both train and be held out")

    def families(self, which: str) -> tuple[tuple[str, ...], tuple[str, ...]]:
        """(backgrounds, airframes) of ``which``: ``train`` (in-family), ``held-out`` or ``all``."""
        if which == "train":
            return self.train_backgrounds, self.train_airframes
        if which == "held-out":
            return self.held_out_backgrounds, self.held_out_airframes
        if which == "all":
            return (
                self.train_backgrounds + self.held_out_backgrounds,
                self.train_airframes + self.held_out_airframes,
            )
        raise ValueError(f"families must be train, held-out or all, got {which!r}")


OUTDOOR = Split(
    ("outdoor", "sky", "cloudy", "urban"), ("quad_x", "quad_h", "octo"), ("treeline", "dusk"), ("quad_plus", "hexa")
)
SKY = Split(("sky", "cloudy"), ("quad_x", "quad_h", "octo"), ("dusk",), ("quad_plus", "hexa"))
SPLITS = {"outdoor": OUTDOOR, "outdoor-small": OUTDOOR, "sky": SKY}
"""The split of each shipped classifier (by preset name)."""
FAMILY_CHOICES = ("train", "held-out", "all")
