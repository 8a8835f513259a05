"""``braille-sim margins``: does the configured device's half-select scheme work?"""
import json
import sys

import numpy as np

from controller.config import load_config


def register(sub):
    p = sub.add_parser("margins", help="write and read margins of the configured device "
                       "(half-select: field and pressure against the scattered thresholds)")
    p.add_argument("--config", metavar="FILE", help="device configuration (YAML); default: shipped")
    p.add_argument("--surface", metavar="FILE", help="response surface (default: the shipped one)")
    p.add_argument("--lines", type=int, default=20, help="Monte Carlo lines for the write yield")
    p.add_argument("--json", action="store_true", help="print one JSON object")
    p.add_argument("--plot", metavar="DIR", help="write PNG figures of the margins into DIR "
                   "(B_c spread against the write fields, the read window)")
    p.set_defaults(run=run_margins)


def _phase(name, m, direction):
    if np.isnan(m.worst):
        return [f"{name} at dP = {m.pressure_kPa:g} kPa: no dot's B_c is known at this pressure"]
    lines = [f"{name} at dP = {m.pressure_kPa:g} kPa ({direction}):",
             f"  selected dot gets {m.selected_field_mT:.1f} mT; the largest B_c over the dots "
             f"is {m.max_critical_field_mT:.1f} mT -> margin {100 * m.selected:+.1f} %",
             f"  worst crosstalk on an unselected dot: {100 * m.worst_crosstalk_ratio:.2f} % of "
             f"its B_c (the largest crosstalk field {m.worst_crosstalk_field_mT:.1f} mT) -> "
             f"margin {100 * m.unselected:+.1f} %",
             f"  pressure alone against the smallest P_cr: margin {100 * m.pressure:+.1f} %"]
    if m.unknown:
        lines.append(f"  {m.unknown} dots' B_c unknown at this pressure (the surface lacks the "
                     "level: an FE failure recorded there, or beyond 0.9 P_cr); not counted")
    return lines


def run_margins(args):
    from cell.line import Line
    from cell.margins import device_margins
    from dotfe.surface import ResponseSurface
    cfg = load_config(args.config)
    if args.lines < 1:
        raise ValueError("--lines must be at least 1")
    if args.plot:
        from cell.margins_plots import output_directory
        output_directory(args.plot)        # a bad DIR fails before the margins are computed
    surface = ResponseSurface.load(args.surface)
    print("  ... building the line and its Monte Carlo copies", file=sys.stderr, flush=True)
    line = Line.build(cfg, surface)
    m = device_margins(line, cfg, args.lines)
    if args.plot:
        from cell.margins_plots import plot_margins
        for path in plot_margins(m, line, cfg, args.plot)[0]:
            print(f"wrote {path}", file=sys.stderr)
    if args.json:
        print(json.dumps(m.to_dict(), default=float))
        return 0 if m.works else 1
    d = cfg.dot
    out = [f"device: {cfg.coils.layout.cells_per_line} cells, dot t = {d.thickness * 1e3:g} mm, "
           f"lambda = {d.prestretch:g} (scatter t {cfg.cell.scatter.thickness_std * 1e3:g} mm, "
           f"lambda {cfg.cell.scatter.prestretch_std:g}); full pulse {m.peak_current_A:.2f} A"]
    out += _phase("erase", m.erase, "ON -> OFF, field down")
    out += _phase("set", m.set, "OFF -> ON, field up")
    out.append(f"write yield over {args.lines} Monte Carlo lines: {100 * m.write_yield:.1f} %")
    window = m.read_window_kPa
    out.append("read window: " + (f"{window[0]:g} to {window[1]:g} kPa (F >= "
               f"{cfg.cell.reading.finger_force * 1e3:g} mN for every ON dot, no OFF dot pops)"
               if window else "none") + f"; smallest P_cr {m.min_critical_pressure_kPa:g} kPa")
    out.append(f"chamber: read level -> suction in {m.to_suction_ms:g} ms, suction -> "
               f"overpressure in {m.to_overpressure_ms:g} ms (one refresh's pneumatic time "
               f"{m.to_suction_ms + m.to_overpressure_ms:g} ms)")
    width = m.min_pulse_width_us
    out.append("minimum full-rail pulse for dot 1 at the erase pressure: "
               + (f"{width:g} us" if width is not None else "none writes it"))
    b = m.best
    out.append("best static operating point: " + ("none (no pressure makes every threshold "
               "known)" if b is None else f"erase at {b['erase_pressure_kPa'] + 0.0:g} kPa, set at "
               f"{b['set_pressure_kPa'] + 0.0:g} kPa, amplitude {100 * b['amplitude']:.0f} %: worst "
               f"margin {100 * b['worst_margin']:+.1f} %"))
    out.append(("THE DEVICE WORKS as configured" if m.works else
                f"THE DEVICE DOES NOT WORK as configured: {m.binding}"))
    print("\n".join(out))
    return 0 if m.works else 1
