"""Pulse scheduling: pack the dots a phase must switch into slots of coils that fire together.

A slot is legal when
- it fires at most ``max_coils`` coils (the supply's peak current: ``braille-sim power``
  checks the supply current and the rail droop for that many coils at once);
- every selected dot gets, from all the slot's coils together, at least ``need`` (T) toward
  its target (the largest dynamic critical field over the line's dots, plus the guard) and
  less than ``ceiling`` (the smallest field at which a dot rebounds, ``cell.slot_model``);
- no other dot gets more than ``allow`` (T, a guard fraction of the smallest dynamic critical
  field) in the direction that would flip it away from what it must show. Dots still waiting
  for their own pulse in this phase are exempt in their target direction (an early snap is the
  snap they need); dots of unknown state (after a power loss) are protected both ways;
and the firmware (not the packer) holds a slot back until its coils have cooled down (the
coil-heating duty limit).

The packer is greedy: dots in a spread order (the phase's dots cut into ``max_coils`` runs, one
pick from each run per slot, so slot-mates sit far apart), each slot takes every next dot that
keeps it legal (compiled with numba: O(slots x dots x line) with the slot's field kept
incremental); ``benchmarks/bench_firmware.py`` times it. The naive plan fires one coil per slot.
"""
from dataclasses import dataclass

import numba
import numpy as np

from cell.dots import dot_name

ON, OFF, UNKNOWN = 1, 0, -1


class SchedulingError(ValueError):
    """A phase no legal slot can write; the message names the dot and the binding limit."""


@dataclass(frozen=True)
class PhaseLimits:
    """What a slot of one phase must respect (SI: T, s)."""
    polarity: int              # +1 set (field up, OFF -> ON), -1 erase (down, ON -> OFF)
    need: float                # field every selected dot must get toward its target
    allow_down: np.ndarray     # per dot: the largest field toward OFF an ON dot may get
    allow_up: np.ndarray       # per dot: the largest field toward ON an OFF dot may get
    max_coils: int
    ceiling: float = np.inf    # a selected dot must get less: above it some dot rebounds


def spread_order(dots, max_coils):
    """The dots cut into ``max_coils`` runs and interleaved: consecutive picks far apart."""
    dots = np.sort(np.asarray(dots, int))
    runs = np.array_split(dots, max(1, min(max_coils, len(dots))))
    longest = max((len(r) for r in runs), default=0)
    return [int(r[i]) for i in range(longest) for r in runs if i < len(r)]


def _violations(field, belief, waiting, limits):
    """Dots a slot's field (T, up positive) would flip away from what they must show."""
    down = np.where((belief != OFF) & ~waiting, -field > limits.allow_down, False)
    up = np.where((belief != ON) & ~waiting, field > limits.allow_up, False)
    return down | up


@numba.njit(cache=True)
def _fill_slot_kernel(order, unit, belief, waiting, polarity, need, ceiling, allow_down,
                      allow_up, max_coils):
    """The greedy slot (see pack) in compiled form: indices of ``order`` taken, -1 padded."""
    n = unit.shape[0]
    field = np.zeros(n)
    trial = np.empty(n)
    chosen = np.full(max_coils, -1)
    in_slot = np.zeros(n, np.bool_)
    count = 0
    for d in order:
        if count == max_coils:
            break
        for i in range(n):
            trial[i] = field[i] + polarity * unit[i, d]
        in_slot[d] = True
        ok = True
        for i in range(n):
            if in_slot[i]:
                if polarity * trial[i] < need or polarity * trial[i] >= ceiling:
                    ok = False
                    break
            elif not waiting[i]:
                if (belief[i] != OFF and -trial[i] > allow_down[i]) or \
                        (belief[i] != ON and trial[i] > allow_up[i]):
                    ok = False
                    break
        if ok:
            field[:] = trial
            chosen[count] = d
            count += 1
        else:
            in_slot[d] = False
    return chosen[:count]


def _fill_slot(order, unit, belief, waiting, limits):
    """One legal slot from ``order`` (dots not yet written), greedily; unit: T per coil."""
    chosen = _fill_slot_kernel(np.asarray(order, np.int64), unit, belief, waiting,
                               float(limits.polarity), float(limits.need),
                               float(limits.ceiling), limits.allow_down,
                               limits.allow_up, int(limits.max_coils))
    return [int(d) for d in chosen]


def _why_alone_fails(d, unit, belief, waiting, limits):
    own = unit[d, d]                 # toward its target, whatever the polarity
    if own < limits.need:
        return (f"its own coil gives {own * 1e3:.1f} mT, under the {limits.need * 1e3:.1f} mT "
                "the line's largest critical field needs (field margin)")
    if own >= limits.ceiling:
        return (f"its own coil gives {own * 1e3:.1f} mT, above the {limits.ceiling * 1e3:.1f} mT "
                "at which a dot of the line rebounds past its barrier and falls back (pulse too "
                "strong)")
    others = waiting.copy()
    others[d] = True
    bad = np.nonzero(_violations(limits.polarity * unit[:, d], belief, others, limits))[0]
    return f"its coil alone would flip {dot_name(int(bad[0]))} by crosstalk"


def pack(dots, unit, belief, limits):
    """Slots (lists of dot indices) writing ``dots`` in one phase.

    unit: (n, n) field (T) at dot i when coil j fires alone with polarity +1 (the crosstalk
    matrix times the pulse's peak current); belief: ON / OFF / UNKNOWN of every dot before the
    phase."""
    belief = np.array(belief, np.int64)
    waiting = np.zeros(len(belief), bool)
    waiting[list(dots)] = True
    unit = np.ascontiguousarray(unit, float)
    order = spread_order(dots, limits.max_coils)
    slots = []
    while order:
        chosen = _fill_slot(order, unit, belief, waiting, limits)
        if not chosen:
            d = order[0]
            raise SchedulingError(f"{dot_name(d)} cannot be written: "
                                  + _why_alone_fails(d, unit, belief, waiting, limits))
        slots.append(chosen)
        waiting[chosen] = False
        belief[chosen] = ON if limits.polarity > 0 else OFF
        taken = set(chosen)
        order = [d for d in order if d not in taken]
    return slots


def naive(dots):
    """One coil at a time, in dot order: the plan to beat."""
    return [[int(d)] for d in sorted(dots)]


def check_slots(slots, unit, belief, limits):
    """The constraint each slot breaks, or [] (an independent check of a plan)."""
    belief = np.array(belief, int)
    waiting = np.zeros(len(belief), bool)
    waiting[[d for s in slots for d in s]] = True
    broken = []
    for k, slot in enumerate(slots):
        field = limits.polarity * unit[:, slot].sum(axis=1)
        if len(slot) > limits.max_coils:
            broken.append(f"slot {k}: {len(slot)} coils at once > {limits.max_coils}")
        if np.any(limits.polarity * field[slot] < limits.need):
            broken.append(f"slot {k}: a selected dot gets less than the needed field")
        if np.any(limits.polarity * field[slot] >= limits.ceiling):
            broken.append(f"slot {k}: a selected dot gets a field at which it rebounds")
        others = waiting.copy()
        others[slot] = True
        bad = np.nonzero(_violations(field, belief, others, limits))[0]
        if len(bad):
            broken.append(f"slot {k}: crosstalk flips dots {bad.tolist()}")
        waiting[slot] = False
        belief[slot] = ON if limits.polarity > 0 else OFF
    return broken
