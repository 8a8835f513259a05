"""The current of an H-bridge pulse through a coil whose flux linkage saturates.

The coil's flux linkage psi(i) is the core FE's, tabulated (``CoilModel.field_curve_linkage``)
and taken piecewise linear between its currents, as ngspice takes the same table
(``coils.spice``'s flux-state element), with the last segment's slope beyond the table. On a
segment the incremental inductance L_k = dpsi/di is constant, so the circuit equation
dpsi/dt = L_k di/dt = emf - R i has the exact solution

    i(t) = emf / R + (i_0 - emf / R) exp(-(t - t_0) / tau_k),     tau_k = L_k / R,

and a pulse is a chain of such pieces: the rail (emf = V) from 0 for the pulse width, then the
body diodes returning the current to the rail (emf = -(V + 2 V_d)) until it is 0. With one
segment it is ``Drive``'s linear closed form. No rail droop (``coils.drive`` has it).
"""
from dataclasses import dataclass
from functools import lru_cache

import numpy as np


@dataclass(frozen=True)
class Piece:
    start: float        # s
    current: float      # A at start
    tau: float          # s: L_k / R of its segment
    steady: float       # A: emf / R, where it heads


def _run(i0, emf, resistance, nodes, inductance, start, duration):
    """The pieces from current ``i0`` under ``emf`` for ``duration`` (s; inf: until the
    current falls to 0), a new piece at each of the table's ``nodes`` (A, ending in inf; one
    ``inductance`` a segment) it crosses; and the time it ends (inf: it settles)."""
    pieces, t, i = [], start, i0
    falling, steady = emf < 0, emf / resistance
    while True:
        k = int(np.searchsorted(nodes, i, side="left" if falling else "right")) - 1
        tau = inductance[k] / resistance
        pieces.append(Piece(t, i, tau, steady))
        if falling:
            target = nodes[k]
            dt = tau * np.log((i - steady) / (target - steady))
        else:
            target = nodes[k + 1]
            if target >= steady:                     # it settles inside this segment
                return pieces, np.inf
            dt = tau * np.log((steady - i) / (steady - target))
        if t + dt - start >= duration or (falling and target == 0.0):
            return pieces, t + dt
        t, i = t + dt, target


def _value(pieces, t):
    starts = np.array([p.start for p in pieces])
    k = np.clip(np.searchsorted(starts, t, side="right") - 1, 0, len(pieces) - 1)
    i0 = np.array([p.current for p in pieces])[k]
    tau = np.array([p.tau for p in pieces])[k]
    steady = np.array([p.steady for p in pieces])[k]
    return steady + (i0 - steady) * np.exp(-(t - starts[k]) / tau)


@lru_cache(maxsize=64)
def pulse_pieces(voltage, resistance, diode_drop, currents, linkage, width):
    """(rise pieces, decay pieces, decay time s) of a pulse of ``width`` (s); ``currents`` and
    ``linkage`` the flux table (tuples, from (0, 0)); ``resistance`` the whole loop's."""
    nodes = np.asarray(currents, float)
    inductance = np.diff(np.asarray(linkage, float)) / np.diff(nodes)
    if nodes[0] != 0 or np.any(inductance <= 0):
        raise ValueError("flux linkage table: must start at 0 and increase with the current")
    nodes, inductance = np.r_[nodes, np.inf], np.r_[inductance, inductance[-1]]
    rise, _ = _run(0.0, voltage, resistance, nodes, inductance, 0.0, width)
    i_end = float(_value(rise, np.array([width]))[0])
    decay, end = _run(i_end, -(voltage + 2 * diode_drop), resistance, nodes, inductance,
                      width, np.inf)
    return tuple(rise), tuple(decay), end - width


def _pieces(voltage, resistance, diode_drop, currents, linkage, width):
    """``pulse_pieces`` of plain floats (the arguments' arrays made hashable for its cache)."""
    return pulse_pieces(float(voltage), float(resistance), float(diode_drop),
                        tuple(map(float, currents)), tuple(map(float, linkage)), float(width))


def pulse_decay_time(voltage, resistance, diode_drop, currents, linkage, width):
    """Time (s) the current takes to fall to 0 after the pulse of ``width`` (s) ends."""
    return _pieces(voltage, resistance, diode_drop, currents, linkage, width)[2]


def pulse_current(t, voltage, resistance, diode_drop, currents, linkage, width):
    """I(t) (A) of the pulse (starting at t = 0, polarity +1; 0 before it and after the
    decay)."""
    rise, decay, decay_time = _pieces(voltage, resistance, diode_drop, currents, linkage, width)
    t = np.asarray(t, float)
    during = _value(list(rise), np.clip(t, 0.0, width))
    after = np.maximum(_value(list(decay), np.clip(t, width, width + decay_time)), 0.0)
    return np.where((t < 0) | (t > width + decay_time), 0.0,
                    np.where(t <= width, during, after))
