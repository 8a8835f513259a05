"""What `braille-sim type` prints: the braille, the refresh plan and the verified outcome."""
from controller.braille import to_unicode
from controller.display import dot_name, dots_to_cells

_LISTED = 8          # dots or slots named in full before "and N more"


def _listed(items):
    more = len(items) - _LISTED
    return ", ".join(items[:_LISTED]) + (f" and {more} more" if more > 0 else "")


def refresh_summary(result):
    rec, plan = result.record, result.plan
    return {
        "braille": to_unicode(dots_to_cells(result.target_on)).rstrip("\u2800"),
        "erase_dots": sum(len(s) for s in plan.erase), "set_dots": sum(len(s) for s in plan.set),
        "slots": plan.slots, "naive_slots": plan.naive_slots,
        "phases": [{"name": n, "start_ms": round(a * 1e3, 3), "end_ms": round(b * 1e3, 3)}
                   for n, a, b in rec.phases],
        "slot_list": [{"t_ms": round(t * 1e3, 3), "polarity": p, "chamber_kPa": round(dp / 1e3, 3),
                       "dots": [dot_name(d) for d in dots]} for t, p, dots, dp in rec.slots],
        "refresh_time_ms": round(result.refresh_time * 1e3, 3),
        "energy_mJ": round(result.energy * 1e3, 3),
        "peak_current_A": round(result.peak_current, 3),
        "wrong_dots": [dot_name(d) for d in result.wrong],
        "finger_erased_dots": [dot_name(d) for d in result.finger_erased],
        "reading_note": result.reading_note,
        "interrupted_at_ms": None if rec.interrupted_at is None else round(rec.interrupted_at * 1e3, 3),
        "fault": rec.fault, "correct": result.correct,
    }


def summary(translation, lines, results, recovery, display, model, wall):
    refreshes = [refresh_summary(r) for r in results]
    device_time = sum(r.refresh_time for r in results) + (recovery.refresh_time if recovery else 0)
    final_ok = (recovery.correct if recovery else results[-1].correct) if results else True
    return {
        "text": translation.text, "table": translation.table, "unicode": translation.unicode,
        "cells_per_line": display.cells_per_line, "display_lines": len(lines), "model": model,
        "refreshes": refreshes,
        "recovery": refresh_summary(recovery) if recovery else None,
        "all_correct": bool(final_ok and all(r.correct for r in results[1 if recovery else 0:])
                            and not any(r.finger_erased for r in results)),
        "device_time_s": round(device_time, 6),
        "energy_J": round(sum(r.energy for r in results)
                          + (recovery.energy if recovery else 0.0), 6),
        "peak_current_A": round(max((r.peak_current for r in results + [recovery] if r),
                                    default=0.0), 3),
        "simulation_wall_s": round(wall, 4),
        "speed_ratio": round(device_time / wall, 3) if wall > 0 else None,
    }


def _refresh_lines(r, full):
    out = [f"  plan: {r['erase_dots']} dots to erase, {r['set_dots']} to set, in {r['slots']} "
           f"slots (one coil at a time: {r['naive_slots']})"]
    if full:
        for ph in r["phases"]:
            out.append(f"    {ph['name']:<9} {ph['start_ms']:8.2f} - {ph['end_ms']:8.2f} ms")
        for k, s in enumerate(r["slot_list"][:_LISTED]):
            kind = "set  " if s["polarity"] > 0 else "erase"
            out.append(f"      {kind} slot {k + 1} at {s['t_ms']:.2f} ms: {', '.join(s['dots'])}")
        if len(r["slot_list"]) > _LISTED:
            out.append(f"      ... {len(r['slot_list']) - _LISTED} more slots")
    if r["interrupted_at_ms"] is not None:
        out.append(f"  POWER LOST at {r['interrupted_at_ms']:.3f} ms")
    elif r["fault"]:
        out.append(f"  FAULT: {r['fault']}")
    if r["wrong_dots"]:
        out.append(f"  {len(r['wrong_dots'])} dots not where they should be: "
                   f"{_listed(r['wrong_dots'])}")
    elif r["interrupted_at_ms"] is None and not r["fault"]:
        out.append("  outcome: every dot where it should be")
    if r["reading_note"]:
        out.append(f"  {r['reading_note']}")
    if r["finger_erased_dots"]:
        out.append(f"  a reading finger presses flat: {_listed(r['finger_erased_dots'])}")
    out.append(f"  refresh {r['refresh_time_ms']:.1f} ms, energy {r['energy_mJ']:.1f} mJ, "
               f"peak coil current {r['peak_current_A']:.1f} A")
    return out


def text_report(s, results, display):
    full = len(s["refreshes"]) <= 3
    out = [f"{s['table']}, {s['cells_per_line']}-cell line, {s['display_lines']} display "
           f"line(s), {s['model']} model"]
    for k, r in enumerate(s["refreshes"]):
        out.append(f"line {k + 1}: {r['braille']}")
        out += _refresh_lines(r, full)
    if s["recovery"]:
        out.append("power-up recovery (the firmware rewrites every dot the cut refresh was "
                   "changing; it cannot sense them):")
        out += _refresh_lines(s["recovery"], full)
    verdict = "every refresh verified" if s["all_correct"] else "NOT every dot verified"
    out.append(f"{verdict}: device time {s['device_time_s'] * 1e3:.1f} ms, energy "
               f"{s['energy_J'] * 1e3:.1f} mJ, peak coil current {s['peak_current_A']:.1f} A; "
               f"simulated in {s['simulation_wall_s']:.2f} s ({s['speed_ratio'] or 0:.2g}x the "
               "device time; the first refresh of a run includes compiling)")
    return "\n".join(out)
