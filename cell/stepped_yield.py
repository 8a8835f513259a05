"""The write yield, time-stepped: Monte Carlo lines written through the line simulator.

The static yield (``margins.write_yield``) compares fields with thresholds. This one plays a
refresh on each scattered line with the line simulator (``cell.line``): the chamber, the coil
currents, every dot's snap dynamics (cut at its asymmetric onset, ``cell.snap``), crosstalk
from the coils fired in the same slot, and the pressure-alone snaps at the effective P_cr. The
refresh, from the read level with every dot ON:

- erase: suction; the even dots are erased, in slots of the supply's coil limit spread along
  the line (the odd dots must hold ON under their neighbours' pulses and the suction);
- set: overpressure; the dots 0 mod 4 are set again (the dots 2 mod 4 must stay OFF under it).

A dot is good when it ends where the pattern wants it and snapped no more often than that.
"""
import numpy as np

from cell.line import Line
from cell.pneumatics import switching_times
from cell.pulses import Pulse
from coils.model import slot_period


def _slots(selected, max_coils):
    """``selected`` in slots of at most ``max_coils`` dots, each slot's dots spread apart."""
    count = max(1, -(-len(selected) // max_coils))
    return [selected[k::count] for k in range(count)]


def refresh_plan(n, config, drive):
    """(pulses, valve commands, end time, wanted final states, snaps wanted per dot)."""
    chamber, coils = config.cell.chamber, config.coils
    switching = switching_times(chamber)
    width = coils.pulse.width
    period = slot_period(width, coils.pulse.slot_gap, drive)
    dots = np.arange(n)
    erased, set_again = dots[dots % 2 == 0], dots[dots % 4 == 0]
    pulses, t = [], switching.to_suction
    for slot in _slots(list(erased), coils.limits.max_simultaneous_coils):
        pulses += [Pulse(int(d), t, width, -1) for d in slot]
        t += period
    t_switch = t
    t += switching.to_overpressure
    for slot in _slots(list(set_again), coils.limits.max_simultaneous_coils):
        pulses += [Pulse(int(d), t, width, +1) for d in slot]
        t += period
    valves = [(0.0, "supply", False), (0.0, "vacuum", True),
              (t_switch, "vacuum", False), (t_switch, "supply", True)]
    wanted = np.ones(n, bool)
    wanted[erased] = False
    wanted[set_again] = True
    snaps_wanted = np.zeros(n, int)
    snaps_wanted[erased] = 1
    snaps_wanted[set_again] = 2
    return pulses, valves, t + 2e-3, wanted, snaps_wanted


def stepped_write_yield(line, monte_carlo_dots, config):
    """(fraction of good dots over the Monte Carlo lines, the bad ones as (line, dot, why))."""
    good = total = 0
    bad = []
    for m, dots in enumerate(monte_carlo_dots):
        copy = Line(dots, line.crosstalk, line.drive, line.chamber, line.chamber_layout)
        pulses, valves, t_end, wanted, snaps_wanted = refresh_plan(len(dots), config, line.drive)
        run = copy.simulate(pulses, valves, t_end, np.ones(len(dots), bool),
                            initial_gauge=config.cell.chamber.supply_gauge_pressure)
        count = np.bincount([s[1] for s in run.snaps], minlength=len(dots))
        ok = (run.final_on == wanted) & (count <= snaps_wanted)
        for d in np.nonzero(~ok)[0]:
            why = f"ends {'ON' if run.final_on[d] else 'OFF'}, snapped {count[d]} times"
            bad.append((m, int(d), why))
        good += int(ok.sum())
        total += len(dots)
    return good / total, bad
