"""The margins of a configured device (``braille-sim margins``) in words: whether its
half-select scheme works (``controller.margins`` computes them on its line).

``config`` is a device configuration, used duck-typed (``config.dot``, ``config.cell``,
``config.coils``): this module does not import the controller that defines it.
"""
import numpy as np


def _against(effective, axisymmetric):
    """A margin against the effective threshold, the same against the fold alone, and which
    binds: the asymmetric onset where it takes some of the margin."""
    if axisymmetric is None or np.isnan(axisymmetric):
        return f"{100 * effective:+.1f} %"
    # the effective thresholds differ from the folds where an onset comes first: it binds
    binds = "asymmetric onset binds" if abs(effective - axisymmetric) > 5e-4 else \
        "axisymmetric fold binds"
    return f"{100 * effective:+.1f} % (against the axisymmetric fold {100 * axisymmetric:+.1f} %: " \
           f"{binds})"


def phase_lines(name, m, direction, axi=None):
    """The report lines of one write phase (``cell.margins.PhaseMargins``, effective
    thresholds; ``axi`` the same phase against the axisymmetric folds alone)."""
    if np.isnan(m.worst):
        return [f"{name} at dP = {m.pressure_kPa:g} kPa: no dot's B_c is known at this pressure"]
    nan = float("nan")
    lines = [f"{name} at dP = {m.pressure_kPa:g} kPa ({direction}):",
             f"  selected dot gets {m.selected_field_mT:.1f} mT; the largest effective B_c over "
             f"the dots is {m.max_critical_field_mT:.1f} mT"
             + ("" if axi is None else f" (axisymmetric {axi.max_critical_field_mT:.1f} mT)")
             + f" -> margin {_against(m.selected, axi.selected if axi else nan)}",
             f"  worst crosstalk on an unselected dot: {100 * m.worst_crosstalk_ratio:.2f} % of "
             f"its B_c (the largest crosstalk field {m.worst_crosstalk_field_mT:.1f} mT) -> "
             f"margin {_against(m.unselected, axi.unselected if axi else nan)}",
             f"  pressure alone against the smallest P_cr: margin "
             f"{_against(m.pressure, axi.pressure if axi else nan)}"]
    if m.unknown:
        lines.append(f"  {m.unknown} dots' B_c unknown at this pressure (the surface lacks the "
                     "level: an FE failure recorded there, or beyond 0.9 P_cr); not counted")
    return lines


def margins_report(m, config, monte_carlo_lines):
    """The margins ``m`` of device ``config`` as text, ending in whether the device works."""
    d = config.dot
    out = [f"device: {config.coils.layout.cells_per_line} cells, dot t = {d.thickness * 1e3:g} mm, "
           f"lambda = {d.prestretch:g} (scatter t {config.cell.scatter.thickness_std * 1e3:g} mm, "
           f"lambda {config.cell.scatter.prestretch_std:g}); full pulse {m.peak_current_A:.2f} A"]
    out.append("thresholds: effective, the lower of the axisymmetric fold and the first "
               "asymmetric onset on each path (Fourier modes)")
    out += phase_lines("erase", m.erase, "ON -> OFF, field down", m.erase_axisymmetric)
    out += phase_lines("set", m.set, "OFF -> ON, field up", m.set_axisymmetric)
    out.append(f"write yield over {monte_carlo_lines} Monte Carlo lines: static "
               f"{100 * m.write_yield:.2f} %, time-stepped (a refresh played on every line) "
               f"{100 * m.write_yield_stepped:.2f} %")
    window = m.read_window_kPa
    out.append("read window: " + (f"{window[0]:g} to {window[1]:g} kPa (F >= "
               f"{config.cell.reading.finger_force * 1e3:g} mN for every ON dot, no OFF dot pops)"
               if window else "none") + f"; smallest effective P_cr {m.min_critical_pressure_kPa:g} "
               f"kPa (axisymmetric {m.min_critical_pressure_axisymmetric_kPa:g} kPa)")
    out.append(f"chamber: read level -> suction in {m.to_suction_ms:g} ms, suction -> "
               f"overpressure in {m.to_overpressure_ms:g} ms (one refresh's pneumatic time "
               f"{m.to_suction_ms + m.to_overpressure_ms:g} ms)")
    width = m.min_pulse_width_us
    out.append("minimum full-rail pulse for cell 1 dot 1 at the erase pressure: "
               + (f"{width:g} us" if width is not None else "none writes it"))
    b = m.best
    out.append("best static operating point: " + ("none (no pressure makes every threshold "
               "known)" if b is None else f"erase at {b['erase_pressure_kPa'] + 0.0:g} kPa, set at "
               f"{b['set_pressure_kPa'] + 0.0:g} kPa, amplitude {100 * b['amplitude']:.0f} %: worst "
               f"margin {100 * b['worst_margin']:+.1f} %"))
    out.append(("THE DEVICE WORKS as configured" if m.works else
                f"THE DEVICE DOES NOT WORK as configured: {m.binding}"))
    return "\n".join(out)
