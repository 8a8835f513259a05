"""Write pulses and the field they put on the dots.

A pulse fires one coil with the rail for its width; its current is the drive's
(``coils.model.Drive``: the rail across the coil, then the body diodes' return until I = 0).
The effective field at dot i is sum_j K[i, j] e(I_j(t)), K the line's crosstalk matrix of
``coils`` (T/A at 1 A, up positive: up sets a dot OFF -> ON) and e the drive's chord-equivalent
current (``Drive.field_current``): a saturating core gives less field per ampere at a higher
current, and every coil's field, at its own dot and at the others, is taken to scale alike
(its pattern kept, its amplitude saturating). ``cell.snap.run_from_rest`` takes that
field, over B_c(0), as the coils' drive of a dot.
"""
from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class Pulse:
    """A write pulse: coil index, start (s), width (s), polarity +1 (up: set) or -1 (erase)."""
    coil: int
    start: float
    width: float
    polarity: int


def coil_currents(drive, pulses, n_coils, t):
    """Current (A) of every coil at times t (s) under ``pulses``: (len(t), n_coils)."""
    t = np.atleast_1d(np.asarray(t, float))
    out = np.zeros((len(t), n_coils))
    for p in pulses:
        out[:, p.coil] += p.polarity * drive.current(t - p.start, p.width)
    return out


def dot_fields(drive, pulses, crosstalk, t):
    """Effective field (T, up positive) at every dot at times t (s): (len(t), n_dots)."""
    return drive.field_current(coil_currents(drive, pulses, crosstalk.shape[1], t)) @ crosstalk.T


def pulse_field(drive, pulses, coupling, t):
    """Effective field (T, up positive) at one dot at times t (s) under ``pulses``;
    ``coupling[j]`` is its field per ampere in coil j (its row of the crosstalk matrix)."""
    return sum(p.polarity * drive.field_drive(t - p.start, p.width) * coupling[p.coil]
               for p in pulses)
