"""Building a response surface: resumption, the Dask path, refusal of bad files and bad grids.

A tiny grid on the coarse test mesh (4 elements through t, aspect 2): two designs that make a
bistable dot and one that cannot buckle, so every status a build records appears.
"""
import json

import pytest

from dotfe.surface import ResponseSurface
from dotfe.surface_file import SurfaceFileError, SurfaceGrid, read_surface
from controller.cli import main
from dotfe.design import Material, MeshSpec
from dotfe.surface_build import build_surface
from dotfe.surface_file import mirror_levels

MESH = MeshSpec(4, 2.0)
GRID = SurfaceGrid(thickness_mm=(0.2, 0.3), prestretch=(0.05, 0.15), pressure_levels=3)


def _build(path, **kwargs):
    return build_surface(path, GRID, Material(), MESH, **kwargs)


@pytest.fixture(scope="module")
def reference(tmp_path_factory):
    """An uninterrupted build on a local pool of two processes."""
    path = tmp_path_factory.mktemp("ref") / "surface.json"
    assert _build(path, workers=2) == 4
    return path


def test_build_records_every_design_with_its_status(reference):
    surface = ResponseSurface.load(reference)
    status = {(r["thickness_mm"], r["prestretch"]): r["status"] for r in surface.records}
    # lambda = 0.05 cannot buckle either plate (edge strain below the onset): recorded, with why
    assert status == {(0.2, 0.05): "failed", (0.3, 0.05): "failed",
                      (0.2, 0.15): "done", (0.3, 0.15): "done"}
    why = surface.record(0.3, 0.05)["failures"][0]
    assert "buckle" in why


def test_interrupted_build_resumes_to_the_same_file(reference, tmp_path):
    path = tmp_path / "surface.json"
    seen = []

    def interrupt(record):
        seen.append(record)
        if len(seen) == 2:
            raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        _build(path, on_saved=interrupt)
    partial = ResponseSurface.load(path).summary()["designs"]
    assert partial["missing"] == 2            # the two finished designs were kept
    assert _build(path) == 2                  # the rerun computes only what is missing
    assert path.read_bytes() == reference.read_bytes()
    assert _build(path) == 0                  # and a finished build has nothing to do


def test_dask_local_cluster_gives_the_same_file(reference, tmp_path):
    distributed = pytest.importorskip("distributed")
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                  dashboard_address=None) as cluster:
        path = tmp_path / "surface.json"
        assert _build(path, dask_address=cluster.scheduler_address) == 4
    assert path.read_bytes() == reference.read_bytes()


def test_a_file_of_another_configuration_is_not_overwritten(reference, tmp_path):
    path = tmp_path / "surface.json"
    path.write_bytes(reference.read_bytes())
    with pytest.raises(SurfaceFileError, match="another mesh"):
        build_surface(path, GRID, Material(), MeshSpec(6, 2.0))
    assert path.read_bytes() == reference.read_bytes()


@pytest.mark.parametrize("damage, message", [
    (lambda text: text[: len(text) // 2], "not valid JSON"),
    (lambda text: text.replace('"done"', '"dune"', 1), "checksum mismatch"),
    (lambda text: text.replace("0.2,", "0.21,", 1), "checksum mismatch"),
    (lambda text: json.dumps({"schema": "someone-else/1", "payload": {}}), "not a braille-sim"),
    (lambda text: "[1, 2, 3]", "not a braille-sim"),
])
def test_corrupted_or_foreign_file_is_refused(reference, tmp_path, damage, message):
    path = tmp_path / "bad.json"
    path.write_text(damage(reference.read_text()))
    with pytest.raises(SurfaceFileError, match=message):
        read_surface(path)


def test_cli_refuses_a_corrupted_file_in_one_line(reference, tmp_path, capsys):
    path = tmp_path / "bad.json"
    path.write_text(reference.read_text()[:-40])
    assert main(["surface", "info", str(path)]) == 2
    err = capsys.readouterr().err.strip()
    assert err.count("\n") == 0 and "not valid JSON" in err


def test_grid_file_unknown_key_has_did_you_mean(tmp_path, capsys):
    grid = tmp_path / "grid.yaml"
    grid.write_text("thickness_mm: [0.2]\nprestrech: [0.15]\n")
    assert main(["surface", "build", "--grid", str(grid), "--out", str(tmp_path / "s.json")]) == 2
    assert "did you mean 'prestretch'" in capsys.readouterr().err
    assert not (tmp_path / "s.json").exists()


@pytest.mark.parametrize("levels", [2, 4, 1])
def test_pressure_levels_must_be_odd_and_at_least_three(levels):
    with pytest.raises(ValueError, match="odd integer"):
        SurfaceGrid(thickness_mm=(0.2,), prestretch=(0.15,), pressure_levels=levels)


def test_extending_the_grid_keeps_every_computed_design(reference, tmp_path):
    path = tmp_path / "surface.json"
    path.write_bytes(reference.read_bytes())
    wider = SurfaceGrid(thickness_mm=(0.2, 0.3), prestretch=(0.05, 0.15, 0.175), pressure_levels=3)
    computed = build_surface(path, wider, Material(), MESH)
    assert computed == 2                          # only the new lambda = 0.175 column
    old = {(r["thickness_mm"], r["prestretch"]): r for r in read_surface(reference)["designs"]}
    for r in read_surface(path)["designs"]:
        if (r["thickness_mm"], r["prestretch"]) in old:
            assert r == old[(r["thickness_mm"], r["prestretch"])]


def test_a_grid_that_drops_computed_designs_is_refused(reference, tmp_path):
    path = tmp_path / "surface.json"
    path.write_bytes(reference.read_bytes())
    narrower = SurfaceGrid(thickness_mm=(0.2,), prestretch=(0.05, 0.15), pressure_levels=3)
    with pytest.raises(SurfaceFileError, match="leaves out 2 computed designs"):
        build_surface(path, narrower, Material(), MESH)
    assert path.read_bytes() == reference.read_bytes()


@pytest.mark.parametrize("levels", [3, 5, 129])
def test_the_mirror_level_of_each_pressure_level_is_its_reverse(levels):
    # B_c^{OFF->ON}(s) is B_c^{ON->OFF}(-s): the level at the reversed index, also where the
    # levels' rounding to 1e-6 leaves them a digit off symmetric (129 levels: -0.885938 and
    # 0.885937)
    assert mirror_levels(SurfaceGrid(pressure_levels=levels).pressure_fraction) == \
        list(reversed(range(levels)))
