"""Named scenarios: (reference, disturbance, stop time)."""

from __future__ import annotations

from dataclasses import dataclass
from types import MappingProxyType
from typing import Callable, Mapping

import numpy as np

from .disturbances import Gusts, NoDisturbance, PaperDisturbance
from .references import FigureEight, Helix, Hover, Step

Profile = Callable[[np.ndarray], np.ndarray]


@dataclass(frozen=True)
class Scenario:
    """A reference generator, a disturbance profile and the default stop time (s)."""

    name: str
    reference: Profile
    disturbance: Profile
    stop: float
    description: str = ""


SCENARIOS: Mapping[str, Scenario] = MappingProxyType(
    {
        "paper": Scenario(
            "paper", Helix(), PaperDisturbance(), 40.0,
            "SPEC §4: helix x=cos 0.5t, y=sin 0.5t, z=0.2t+2, psi=pi/3 with the paper's disturbances",
        ),
        "hover": Scenario("hover", Hover(), NoDisturbance(), 10.0, "hover at (0, 0, 1), psi 0"),
        "step": Scenario(
            "step", Step(), NoDisturbance(), 10.0, "1 m step in x, y, z at t = 1 s from the origin"
        ),
        "figure8": Scenario(
            "figure8", FigureEight(), NoDisturbance(), 40.0,
            "lemniscate x = sin 0.5t, y = 0.5 sin t at z = 1",
        ),
        "gusts": Scenario(
            "gusts", Hover(), Gusts(), 20.0, "hover at (0, 0, 1) under deterministic 1-cosine gusts"
        ),
    }
)


def get_scenario(name: str) -> Scenario:
    """Look a scenario up by name (ValueError listing the known names otherwise)."""
    try:
        return SCENARIOS[name]
    except KeyError:
        raise ValueError(f"unknown scenario {name!r}; known: {', '.join(SCENARIOS)}") from None
