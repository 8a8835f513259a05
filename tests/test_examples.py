"""Each example is imported and run, and one number it computes is checked (as scikit-fem does)."""
import json
import importlib.util
from pathlib import Path

import pytest

EXAMPLES = Path(__file__).resolve().parent.parent / "examples"


def _load(name):
    spec = importlib.util.spec_from_file_location(name, EXAMPLES / f"{name}.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_coil_field_map():
    # own-dot effective field per ampere of the default coil's winding (mT/A, exact loop
    # sums) against the same average of the magnetostatic FE with a core of mu_r = 1, an
    # independent discretization of the same field (agreement measured 0.01 %; 0.5 % asked)
    import dataclasses
    from coils.config import CoilSystemConfig, CoreConfig
    from coils.core_fe import solve_core
    from coils.effective import effective_field
    config = CoilSystemConfig()
    air = dataclasses.replace(config, core=CoreConfig(relative_permeability=1.0))
    fe = solve_core(air)
    expected = effective_field(fe.field_per_ampere, [0.0], config.coil.gap_to_dot,
                               config.layout.dot_diameter / 2, config.layout.weighting)[0]
    assert _load("coil_field_map").main() == pytest.approx(expected * 1e3, rel=5e-3)


@pytest.mark.slow
def test_scaling_exponents_quick():
    # three smooth scaled-up designs (D/t 11.6 to 49): the critical-field exponent, fitted from
    # our FE, must carry the paper's sign and order, -1 (Fig. 2c); measured -1.11 on eight
    # designs (closing note of issue 2). The band is wide because three points fit it.
    exponents = _load("scaling_exponents").main(quick=True)
    assert -1.5 < exponents["critical_field"] < -0.7


def test_wrinkling_phase_diagram_quick():
    # lambda = 0.1: D/t = 30 stays smooth and D/t = 45 wrinkles (some n >= 1 unstable at the
    # fabricated state); the paper's empirical boundary is D/t = 50 (t = 0.02 D, Fig. 2a), so
    # our check puts it lower: measured between 35 and 40 (closing note of issue 7)
    results, ours = _load("wrinkling_phase_diagram").main(quick=True)
    assert [w for w, _, _ in results.values()] == [False, True]
    assert 30 < ours < 45


@pytest.mark.slow
def test_dot_3d_quick_snaps_both_remanences():
    """examples/dot_3d.py on its quick meshes: the 3-D height within 5 % of the axisymmetric
    one, and with either remanence the tilted field takes the dot over to the dimple below the
    axisymmetric fold (the 3-D path may only lose stability earlier: it has every mode the
    axisymmetric one has, and more)."""
    out = _load("dot_3d").main(quick=True, tilts=(1.0,))
    assert out["h_mid_mm"] == pytest.approx(out["axisymmetric_h_mid_mm"], rel=0.05)
    for b in (out["critical_field_mT"][1.0], out["quadrant_critical_field_mT"]):
        assert 0 < b < out["axisymmetric_fold_mT"]


@pytest.mark.slow
def test_dot_3d_designs_quick_table():
    """examples/dot_3d_designs.py run on its quick meshes for one design: the 3-D snap comes
    below the axisymmetric fold (the 3-D path has every mode the axisymmetric one has, and
    more), and suction at -0.45 P_cr lowers B_c in both models (it pulls the bump the way the
    field pushes it)."""
    [(_, d3, ax)] = _load("dot_3d_designs").main(quick=True, designs=((0.2, 0.15),))
    assert 0 < d3["critical_field_mT"] < ax["B_c_fold_mT"]
    assert d3["critical_field_assisted_mT"] < d3["critical_field_mT"]
    assert ax["B_c_assisted_fold_mT"] < ax["B_c_fold_mT"]
    assert d3["blocking_force_mN"] > 0


def test_dot_3d_designs_reads_saved_runs(tmp_path, monkeypatch):
    """The table from saved ``dot3d --json`` runs (the default way, a 3-D run taking half an
    hour): the file named by the design is read, and each row's percentages are the 3-D value
    against the axisymmetric ones (here a 10 % lower B_c against the fold)."""
    m = _load("dot_3d_designs")
    saved = {"mesh": "48 around x 10 ring x 3 through t", "height_mid_mm": 0.45,
             "height_top_mm": 0.42, "critical_field_mT": 540.0, "snapped": True,
             "critical_field_assisted_mT": 290.0, "critical_pressure_kPa": 60.0,
             "pressure_fold_kPa": 61.0, "blocking_force_mN": 59.0}
    (tmp_path / "d3_0.2_0.15.json").write_text(json.dumps(saved))
    axi = {"h_mid_mm": 0.45, "h_top_mm": 0.42, "B_c_fold_mT": 600.0, "B_c_onset_mT": 540.0,
           "assist_kPa": -32.7, "B_c_assisted_fold_mT": 380.0, "B_c_assisted_onset_mT": 270.0,
           "P_cr_fold_kPa": 72.7, "P_cr_onset_kPa": 65.3, "F_mN": 60.0}
    monkeypatch.setattr(m, "axisymmetric", lambda t, lam, quick=False: axi)
    [(design, d3, _)] = m.main(source=tmp_path, designs=((0.2, 0.15),))
    assert design == (0.2, 0.15) and d3 == saved
    text = "\n".join(m._row(0.2, 0.15, d3, axi))
    assert "fold 600.0 (-10.0 %)" in text and "Fourier onset 540.0 (+0.0 %)" in text
