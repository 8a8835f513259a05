"""The chambers under a line's dots: their layout, their valve commands and the volume the dots
sweep when they snap (the bookkeeping of ``cell.line``; the physics is ``cell.pneumatics`` and
``cell.valves``).

- Layout "line" (the default): one chamber under the whole line. Layout "cell": each cell c
  (dots 6c .. 6c + 5, ``coils.config.DOTS_PER_CELL``) has its own chamber of base_volume /
  cells, the same total volume as the line's chamber (design choice), with the same valves,
  sources and leak, every conductance scaled by 1 / cells. Flow scales with C and dp/dt with
  q / V, so under the same commands a cell's chamber follows the line chamber's pressure
  history and switches in the same time. The cells' chambers exchange no air (sealed
  partitions).
- Commands: (t, valve, open) acts on every chamber, (t, valve, open, cell) on that cell's
  chamber only (layout "cell").
- Swept volume: ``DotArray.swept_volume`` is the FE's volume between the shell's bottom face and
  its base plane, ON minus OFF (``dotfe.characterize``: bottom.volume(u_on) - bottom.volume
  (u_off)), positive: the dome's cavity is part of the chamber. A dot snapping ON -> OFF
  inverts into the chamber and shrinks it by that volume, OFF -> ON enlarges it. The change is
  a linear ramp over half the dot's natural period (pi / omega_0): a snap-through is about half a
  swing of the lowest mode, from one well to the other; the chamber's own time is tens of ms,
  so only the volume and that it is fast matter, not the ramp's profile. A field snap's ramp is
  centred on the instant the dot crosses its flat state (mid-travel); a pressure snap's starts
  where the pressure reaches P_cr (the dot leaves its well there). Overlapping ramps of one
  chamber (the dots of one slot) merge into one over their union with their summed volume: the
  volume after them is exact, and the chamber is integrated in one piece instead of one per snap
  (every ramp end restarts the solver, 0.25 ms each).
"""
from dataclasses import replace

import numpy as np

from cell import pneumatics
from coils.config import DOTS_PER_CELL

LAYOUTS = ("line", "cell")
OUTPUT_STEP = 1e-4          # s, the chamber's output grid: the pressure snaps are found on it


def chamber_index(layout, n_dots):
    """The chamber of every dot (0 for a shared chamber, the cell's index for "cell")."""
    if layout == "line":
        return np.zeros(n_dots, int)
    if layout == "cell":
        if n_dots % DOTS_PER_CELL:
            raise ValueError(f"chamber_layout 'cell' needs whole cells of {DOTS_PER_CELL} dots, "
                             f"got {n_dots} dots")
        return np.arange(n_dots) // DOTS_PER_CELL
    raise ValueError(f"chamber_layout: must be one of {', '.join(map(repr, LAYOUTS))}, "
                     f"got {layout!r}")


def cell_chamber(config, cells):
    """One of ``cells`` chambers sharing the line chamber ``config``: volume and every
    conductance (valves and leak) divided by ``cells``."""
    def scaled(valve):
        return replace(valve, conductance=valve.conductance / cells)
    return replace(config, base_volume=config.base_volume / cells,
                   supply_valve=scaled(config.supply_valve),
                   vacuum_valve=scaled(config.vacuum_valve),
                   vent_valve=scaled(config.vent_valve),
                   leak_conductance=config.leak_conductance / cells)


def split_commands(valves, n_chambers, layout):
    """Per chamber, its (t, valve, open) commands: 3-tuples go to all, 4-tuples to one cell."""
    out = [[] for _ in range(n_chambers)]
    for command in valves:
        if len(command) == 3:
            for chamber in out:
                chamber.append(tuple(command))
            continue
        if len(command) != 4:
            raise ValueError(f"valves: a command is (t, valve, open) or (t, valve, open, cell), "
                             f"got {command!r}")
        cell = command[3]
        if layout != "cell":
            raise ValueError(f"valves: {command!r} addresses a cell's chamber, but "
                             f"chamber_layout is {layout!r} (one chamber)")
        if isinstance(cell, bool) or not isinstance(cell, (int, np.integer)) \
                or not 0 <= cell < n_chambers:
            raise ValueError(f"valves: cell index must be an integer in [0, {n_chambers}), "
                             f"got {cell!r}")
        out[int(cell)].append(tuple(command[:3]))
    return out


def snap_ramps(snaps, dots, chamber_of, n_chambers):
    """Per chamber, the volume ramps (t_start, dV, duration) of ``snaps`` (LineRun.snaps),
    overlapping ones merged."""
    half_period = np.pi / dots.snap.omega
    ramps = [[] for _ in range(n_chambers)]
    for when, d, direction, cause in snaps:
        dv = float(dots.swept_volume[d]) * (1.0 if direction == "off_to_on" else -1.0)
        dur = float(half_period[d])
        start = when if cause == "pressure" else when - 0.5 * dur
        ramps[chamber_of[d]].append((max(start, 0.0), dv, dur))
    return [_merged(r) for r in ramps]


def _merged(ramps):
    out = []
    for ts, dv, dur in sorted(ramps):
        if out and ts < out[-1][0] + out[-1][2]:
            s, v, d = out[-1]
            out[-1] = (s, v + dv, max(s + d, ts + dur) - s)
        else:
            out.append((ts, dv, dur))
    return out


def simulate(config, commands, ramps, t_end, initial_gauge):
    """The ChamberResult of every chamber; chambers with the same commands and ramps are
    integrated once (and share the result)."""
    done, out = {}, []
    for cmds, rs in zip(commands, ramps):
        key = (tuple(cmds), tuple(rs))
        if key not in done:
            done[key] = pneumatics.simulate(config, cmds, t_end, initial_gauge=initial_gauge,
                                            volume_ramps=rs, output_step=OUTPUT_STEP)
        out.append(done[key])
    return out


def largest_change(before, after):
    """max |p_after - p_before| (Pa) over the chambers and the run, on ``after``'s output times
    (``before`` interpolated: it lacks the ramps, so it is the smooth one)."""
    change = 0.0
    for b, a in zip(before, after):
        if a is not b:
            change = max(change, float(np.max(np.abs(a.pressure - np.interp(a.t, b.t,
                                                                             b.pressure)))))
    return change
