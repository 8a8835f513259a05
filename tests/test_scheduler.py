"""The pulse scheduler's constraints, on synthetic crosstalk matrices where each case is set
exactly, and on the shipped line; an independent checker replays every plan."""
import numpy as np
import pytest

from controller.scheduler import (OFF, ON, UNKNOWN, PhaseLimits, SchedulingError, check_slots,
                                  naive, pack, spread_order)

N = 24
OWN = 0.4                                   # T per coil at its own dot


def _unit(neighbour):
    """Own field OWN, ``neighbour`` x OWN at the two adjacent dots, nothing farther."""
    k = np.eye(N) * OWN
    for i in range(N - 1):
        k[i, i + 1] = k[i + 1, i] = neighbour * OWN
    return k


def _limits(polarity=-1, need=0.3, allow=0.1, max_coils=4):
    return PhaseLimits(polarity, need, np.full(N, allow), np.full(N, allow), max_coils)


def test_spread_order_interleaves_runs():
    assert spread_order(range(8), 4) == [0, 2, 4, 6, 1, 3, 5, 7]
    assert sorted(spread_order([5, 1, 9], 4)) == [1, 5, 9]


@pytest.mark.parametrize("neighbour", [0.0, 0.1, 0.2])
def test_plans_respect_every_limit(neighbour):
    """Random phases: at most max_coils per slot, every selected dot gets its field, no other
    dot gets more than allowed toward a flip; each dot is written exactly once."""
    rng = np.random.default_rng(7)
    unit = _unit(neighbour)
    for _ in range(20):
        dots = np.nonzero(rng.random(N) < 0.6)[0]
        belief = np.where(rng.random(N) < 0.5, ON, OFF)
        belief[dots] = ON
        slots = pack(dots, unit, belief, _limits())
        assert sorted(d for s in slots for d in s) == sorted(dots.tolist())
        assert max(map(len, slots)) <= 4
        assert check_slots(slots, unit, belief, _limits()) == []


def test_crosstalk_keeps_neighbours_out_of_a_slot():
    """Two adjacent coils together put 2 x 0.2 x 0.4 = 0.16 T > 0.1 T allowed on the dot
    between them's neighbour... so a slot never holds dots at distance 2 with an unselected
    dot between them; alone each coil gives 0.08 T and is legal."""
    unit = _unit(0.2)
    belief = np.full(N, ON)
    dots = np.arange(0, N, 2)                # every other dot: the odd ones must hold
    slots = pack(dots, unit, belief, _limits())
    for s in slots:
        assert not any(abs(a - b) == 2 for a in s for b in s if a != b)
    assert check_slots(slots, unit, belief, _limits()) == []
    # the checker is not a rubber stamp: the slot it forbids is reported
    assert check_slots([[0, 2]], unit, belief, _limits()) != []


def test_unknown_dots_are_protected_both_ways():
    """A dot of unknown state (after a power loss) may be ON or OFF: a field either way that
    could flip it is refused, where the same field on a dot believed OFF is harmless."""
    unit = _unit(0.3)                        # 0.12 T at the neighbour, above 0.1 allowed
    believed_off = np.full(N, OFF)
    believed_off[[4]] = ON                   # erase dot 4; dot 5 believed OFF: a down push is fine
    assert pack([4], unit, believed_off, _limits()) == [[4]]
    unknown = believed_off.copy()
    unknown[5] = UNKNOWN
    with pytest.raises(SchedulingError, match="crosstalk"):
        pack([4], unit, unknown, _limits())


def test_a_field_too_weak_is_named():
    with pytest.raises(SchedulingError, match="field margin"):
        pack([3], _unit(0.0), np.full(N, ON), _limits(need=0.5))


def test_naive_plan_is_one_coil_per_slot_and_legal():
    unit, belief = _unit(0.2), np.full(N, ON)
    slots = naive([5, 1, 3])
    assert slots == [[1], [3], [5]]
    assert check_slots(slots, unit, belief, _limits()) == []


def test_shipped_line_plans_are_legal_and_four_times_shorter(shipped_line):
    """Every dot of the shipped line changing: 240 dots in 60 slots of 4 (crosstalk there is
    under 1 % of the own field, far inside the guard), every slot passing the checker."""
    from controller.firmware import Firmware
    config, line, slot_model = shipped_line
    fw = Firmware(line, slot_model, config)
    plan = fw.plan(np.full(len(line.dots), OFF), np.ones(len(line.dots), bool))
    assert len(plan.set) == 60 and plan.naive_slots == 240
    assert check_slots(plan.set, fw.unit, np.full(len(line.dots), OFF), fw.set_limits) == []
