"""The ``cell`` section of the device configuration: the dots' scatter and dynamics, the
chamber under a line (and whether each cell has its own), and the reading finger. Defaults are
cited where they are set."""
from dataclasses import dataclass, field

from cell.chambers import LAYOUTS
from cell.dots import DynamicsConfig, ScatterConfig
from cell.pneumatics import ChamberConfig
from dotfe.units import check, unit


@dataclass(frozen=True)
class ReadingConfig:
    """A reading finger. 50 mN: the normal force of an index finger reading braille, the
    figure behind the standard's blocking-force minimum (paper section 2, after Runyan and
    Blazie 2011)."""
    finger_force: float = field(default=50e-3, metadata=unit("mN"))

    def __post_init__(self):
        check(self, [("finger_force", lambda v: v > 0, "positive")])


@dataclass(frozen=True)
class CellConfig:
    scatter: ScatterConfig = field(default_factory=ScatterConfig)
    dynamics: DynamicsConfig = field(default_factory=DynamicsConfig)
    chamber: ChamberConfig = field(default_factory=ChamberConfig)
    # "line": one chamber under the whole line (``chamber`` above); "cell": each cell its own,
    # of 1 / cells of its volume and conductances (``cell.chambers``). "line" is the design
    # choice: three valves per line instead of per cell; "cell" lets a cell be erased alone.
    chamber_layout: str = "line"
    reading: ReadingConfig = field(default_factory=ReadingConfig)

    def __post_init__(self):
        check(self, [("chamber_layout", lambda v: v in LAYOUTS,
                       f"one of {', '.join(map(repr, LAYOUTS))}")])
