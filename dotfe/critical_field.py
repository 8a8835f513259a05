"""The critical field a dot needs for the writes a coil must manage.

A write is ``(direction, dP)``: ``"on_to_off"`` or ``"off_to_on"`` at the chamber pressure
difference dP (Pa, suction < 0). Every field is the effective one: the lower of the
axisymmetric fold and the first asymmetric onset. ``write_critical_field`` answers from the shipped response
surface when the design lies in its grid and the surface was built with the same material and
mesh; otherwise from the finite-element model, through the mirror relation
B_c OFF->ON(dP) = B_c ON->OFF(-dP) (``dotfe.design.on_to_off_pressure``). Never a hand-set
threshold.
"""
from dataclasses import dataclass

from dotfe.design import on_to_off_pressure
from dotfe.units import section_to_mapping


@dataclass(frozen=True)
class WriteField:
    """The critical field of each write (T, in the order given), the largest of them, and
    where they came from (``"response surface <file name>"`` or ``"dotfe"``)."""
    fields: tuple
    source: str

    @property
    def field(self):
        return max(self.fields)


def _quiet(text):
    pass


def surface_write_field(design, material, mesh, writes, say=None, surface=None):
    """The writes' critical fields from a response surface (default: the shipped one), or
    None when the surface cannot answer: another material or mesh, a design outside its grid or
    next to a failed record, no surface at all (``say`` is told why)."""
    from dotfe.surface import ResponseSurface
    say = say or _quiet
    try:
        surface = ResponseSurface.load(surface)
        if (surface.payload["material"] != section_to_mapping(material)
                or surface.payload["mesh"] != section_to_mapping(mesh)):
            say("response surface not usable here (another material or mesh)")
            return None
        dot = surface.dot(design.thickness * 1e3, design.prestretch, design.diameter * 1e3)
        fields = [dot.critical_field(dP, direction) for direction, dP in writes]
        folds = [dot.critical_field(dP, direction, "axisymmetric") for direction, dP in writes]
    except ValueError as err:           # outside the grid, a failed neighbour, no surface
        say(f"response surface not usable here ({err})")
        return None
    say("effective critical field of the configured dot " + ", ".join(
        f"{dir_} at dP = {dP / 1e3:g} kPa: {1e3 * b:.1f} mT ({dot.binding(b, a)} binds; "
        f"axisymmetric {1e3 * a:.1f} mT)" for (dir_, dP), b, a in zip(writes, fields, folds))
        + f" (response surface {surface.path.name})")
    return WriteField(tuple(fields), f"response surface {surface.path.name}")


def fe_write_field(design, material, mesh, writes, say=None):
    """The writes' effective critical fields from the finite-element model: one fabrication,
    then per write the ON state pressurized to the mirrored ON->OFF pressure, its field fold,
    and the first asymmetric onset before it (``dotfe.asymmetric``), the lower of the two."""
    from dotfe.fabrication import fabricate
    from dotfe.loading import critical_load, pressurize
    say = say or _quiet
    from dotfe.asymmetric import DEFAULT_MODES, onset, path_stability
    from dotfe.azimuthal import FourierModes
    fab = fabricate(design, material, mesh)
    fm = FourierModes(fab.model)
    fields = []
    for direction, dP in writes:
        dP_on_to_off = on_to_off_pressure(direction, dP)
        say(f"effective critical field of the configured dot, {direction} at dP = "
            f"{dP / 1e3:g} kPa (dotfe, with the Fourier-mode check)")
        u = pressurize(fab, fab.u_on, dP_on_to_off)
        snap = critical_load(fab, u, "field", dP_on_to_off)
        mode, load = onset(path_stability(fab, snap, "field", dP_on_to_off, DEFAULT_MODES, fm))
        fields.append(snap.critical_load if not mode else min(snap.critical_load, load))
    return WriteField(tuple(fields), "dotfe")


def write_critical_field(design, material, mesh, writes, say=None, surface=None):
    """``WriteField`` of the writes: from the response surface when it can answer, else from
    the finite-element model. ``say(text)`` hears each step (which source, which write)."""
    found = surface_write_field(design, material, mesh, writes, say, surface)
    if found is not None:
        return found
    return fe_write_field(design, material, mesh, writes, say)
