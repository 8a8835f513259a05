"""dotfe.solid3d: the paper's protocol in three dimensions (issue 16).

One dot as a 3-D total-Lagrangian solid: 27-node hexahedra on an O-grid disk (``mesh``,
``element``), the axisymmetric model's nearly incompressible neo-Hookean law and Zhao et al.'s
hard-magnetic energy with the four-quadrant or the radial-equivalent remanence (``model``,
compiled element loops in ``assembly``), a sparse direct solver chosen by measurement
(``linsolve``: MKL PARDISO where installed, else SuperLU), Newton and arclength (``solver``),
the fabrication push (``protocol``), the tilted field followed through the snap (``writing``,
by the load ramp of ``ramp``), the follower pressure on the bottom face (``pressure``: the
chamber volume, its gradient and Hessian), the critical pressure and a pressurized dot
(``suction``), the flat indenter's blocking force (``indenter``), and one design start to end
(``characterize``). Nothing here imports the axisymmetric solver's internals::

    from dotfe.design import DotDesign, Material
    from dotfe.solid3d import Mesh3DSpec, fabricate3d, field_path
    dot = fabricate3d(DotDesign(thickness=0.2e-3), Material(), Mesh3DSpec(48, 10, 3), "radial")
    snap = field_path(dot, dot.u_on, tilt_deg=1.0)
    p_cr = critical_pressure(dot, dot.u_on).critical_pressure          # Pa
    F = blocking_force(dot, dot.u_on).blocking_force                   # N
"""
from dotfe.solid3d.mesh import Mesh3DSpec, build_mesh
from dotfe.solid3d.protocol import Dot3D, fabricate3d
from dotfe.solid3d.indenter import blocking_force
from dotfe.solid3d.suction import critical_pressure, pressurize
from dotfe.solid3d.writing import Snap3D, field_path, field_ramp

__all__ = ["Mesh3DSpec", "build_mesh", "Dot3D", "fabricate3d", "Snap3D", "field_path",
           "field_ramp", "critical_pressure", "pressurize", "blocking_force"]
