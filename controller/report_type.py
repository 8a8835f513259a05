"""`braille-sim type`: a text shown on the simulated display (``type_text``), and what it
prints: the braille, the refresh plan and the verified outcome of every refresh.

Importing it is cheap (the display, its scheduler and numba load only when one is built), so
the command line can read ``STEPPED_UP_TO`` for its help."""
import time
from pathlib import Path

from controller.braille import to_unicode

_LISTED = 8          # dots or slots named in full before "and N more"
STEPPED_UP_TO = 5    # refreshes simulated time-stepped by default; more use the slot model
ENERGY_NOTE = ("coil-pulse energy by the closed-form drive: the saturating coil on an ideal "
               "rail; the chamber's energy is not modelled; `power` also simulates the "
               "sagging rail, and prints both for its worst-case refresh")


def _listed(items):
    more = len(items) - _LISTED
    return ", ".join(items[:_LISTED]) + (f" and {more} more" if more > 0 else "")


def refresh_summary(result):
    from cell.dots import dot_name
    from controller.display import dots_to_cells   # numba: only once there is a result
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
        "coil_pulse_energy_closed_form_mJ": round(result.energy * 1e3, 3),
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
        "coil_pulse_energy_closed_form_J": round(sum(r.energy for r in results)
                                                 + (recovery.energy if recovery else 0.0), 6),
        "energy_note": ENERGY_NOTE,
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
    out.append(f"  refresh {r['refresh_time_ms']:.1f} ms, coil-pulse energy "
               f"{r['coil_pulse_energy_closed_form_mJ']:.1f} mJ, peak coil current "
               f"{r['peak_current_A']:.1f} A")
    return out


def text_report(s, results, display):
    full = len(s["refreshes"]) <= 3
    out = [f"{s['table']}, {s['cells_per_line']}-cell line, {s['display_lines']} display "
           f"line(s), {s['model']} model; dot thresholds effective (the lower of the "
           "axisymmetric fold and the first asymmetric onset)"]
    for k, r in enumerate(s["refreshes"]):
        out.append(f"line {k + 1}: {r['braille']}")
        out += _refresh_lines(r, full)
    if s["recovery"]:
        out.append("power-up recovery (the firmware rewrites every dot the cut refresh was "
                   "changing; it cannot sense them):")
        out += _refresh_lines(s["recovery"], full)
    verdict = "every refresh verified" if s["all_correct"] else "NOT every dot verified"
    out.append(f"{verdict}: device time {s['device_time_s'] * 1e3:.1f} ms, coil-pulse energy "
               f"{s['coil_pulse_energy_closed_form_J'] * 1e3:.1f} mJ, peak coil current "
               f"{s['peak_current_A']:.1f} A; "
               f"simulated in {s['simulation_wall_s']:.2f} s ({s['speed_ratio'] or 0:.2g}x the "
               "device time; the first refresh of a run includes compiling)")
    out.append(f"({ENERGY_NOTE})")
    return "\n".join(out)


def build_display(config=None, surface=None, progress=None, cache=True):
    """A fresh ``Display`` of the device configuration file ``config`` (default: shipped) with
    dots from the response surface file ``surface`` (default: the shipped one); ``cache``
    False builds it afresh and stores nothing (the device build cache)."""
    from dotfe.surface import ResponseSurface
    from controller.build_cache import BuildCache
    from controller.config import load_config
    from controller.display import Display
    device = load_config(config)
    surface = ResponseSurface.load(surface) if surface else None
    return Display.build(device, surface, progress=progress,
                         cache=BuildCache(enabled=cache, say=progress))


def type_text(text, grade=1, table=None, lines=None, model="auto", power_loss_ms=None,
              config=None, surface=None, plot=None, progress=None, cache=True,
              mark_unknown=False):
    """Show ``text`` on a fresh simulated display, line by line (at most ``lines`` display
    lines, panning), and verify every refresh. ``model``: "stepped" (every pulse time-stepped),
    "slots" (per-dot dynamic thresholds) or "auto" (stepped up to ``STEPPED_UP_TO``
    refreshes); ``power_loss_ms``: cut the power that far into the first refresh, then power
    up and recover; ``plot``: a directory for the timeline PNG (``controller.timeline_plot``:
    a panel a refresh up to its MAX_PANELS time-stepped ones, else a summary), its path listed
    in ``summary["plots"]``. Returns (summary dict, its text report);
    ``summary["all_correct"]`` says whether every dot ended where it should. ``cache`` False:
    build the device afresh and store nothing (``controller.build_cache``); ``mark_unknown``:
    a placeholder cell for what the table cannot translate, not an error."""
    from controller.layout import pages
    from controller.translate import UntranslatableError, translate
    try:
        translation = translate(text, grade=grade, table=table,
                                on_unknown="mark" if mark_unknown else "raise")
    except UntranslatableError as err:
        raise err.with_hint("--mark-unknown shows a placeholder cell in their place") from None
    if plot and Path(plot).exists() and not Path(plot).is_dir():
        raise ValueError(f"--plot {plot}: exists and is not a directory")
    display = build_display(config, surface, progress, cache)
    if translation.untranslated and progress:
        progress(f"a placeholder cell stands for the untranslated "
                 f"{translation.untranslated_listed()} (--mark-unknown)")
    every = pages(translation, display.cells_per_line)
    shown = every[:lines]
    if len(shown) < len(every) and progress:
        progress(f"showing {len(shown)} of the text's {len(every)} display lines (--lines); "
                 "the rest is not shown")
    model = model if model != "auto" else ("stepped" if len(shown) <= STEPPED_UP_TO else "slots")
    start = time.perf_counter()
    results, recovery = [], None
    for k, cells in enumerate(shown):
        loss = power_loss_ms * 1e-3 if (k == 0 and power_loss_ms is not None) else None
        results.append(display.show_cells(cells, model, power_loss_at=loss))
        if loss is not None:
            recovery = display.power_up(model)
    wall = time.perf_counter() - start
    s = summary(translation, shown, results, recovery, display, model, wall)
    if plot:
        from controller.timeline_plot import TIMELINE_FILE, plot_timeline
        Path(plot).mkdir(parents=True, exist_ok=True)
        path, _ = plot_timeline(results + ([recovery] if recovery else []), display,
                                Path(plot) / TIMELINE_FILE)
        s["plots"] = [str(path)]
    s["display_lines_of_text"] = len(every)
    return s, text_report(s, results, display)
