"""Hull generators: offsets tables, the closed mesh, and the parametric form."""

import numpy as np
import pytest

from ship_sim_ros.physics.geometry.hull import (
    ParametricHullParameters,
    box_hull,
    offsets_hull,
    parametric_hull,
    read_offsets_csv,
    wigley_hull,
)
from ship_sim_ros.physics.vessel.hydrostatics import upright_hydrostatics


def test_offsets_table_of_a_box_gives_box_hydrostatics(config_dir):
    stations, ys, zs = read_offsets_csv(config_dir / "hulls" / "box_barge_offsets.csv")
    assert stations.tolist() == [0.0, 25.0, 50.0, 75.0, 100.0]
    hull = offsets_hull(stations, ys, zs, n_points=40)
    hs = upright_hydrostatics(hull, 3.0, 1025.0, kg=3.0)
    assert hs.volume_m3 == pytest.approx(3000.0, rel=5e-3)
    assert hs.KB_m == pytest.approx(1.5, rel=5e-3)
    assert hs.BMt_m == pytest.approx(100 / 36, rel=5e-3)


def test_offsets_section_not_starting_on_centreplane_is_closed():
    hull = offsets_hull(np.array([0.0, 1.0]), [np.array([1.0, 1.0])] * 2, [np.array([0.0, 2.0])] * 2, n_points=12)
    assert np.all(hull.half_breadths[:, 0] == 0.0)
    assert upright_hydrostatics(hull, 1.0, 1000.0).volume_m3 == pytest.approx(2.0, rel=2e-2)


@pytest.mark.parametrize("hull", [box_hull(10, 2, 2, n_sections=5), wigley_hull(3.0, 0.3, 0.2),
                                  parametric_hull(ParametricHullParameters(100, 16, 5, 10))])
def test_mesh_is_closed_and_outward(hull):
    mesh = hull.mesh()
    # A closed surface has zero total vector area, and Gauss gives a positive volume.
    assert np.allclose((mesh.normals * mesh.areas[:, None]).sum(axis=0), 0.0, atol=1e-9 * mesh.areas.sum())
    assert mesh.enclosed_volume > 0
    # ... and zero total moment of the vector area, ∮ r × n dS = 0.
    centroids = mesh.vertices[mesh.triangles].mean(axis=1)
    moment = np.cross(centroids, mesh.normals * mesh.areas[:, None]).sum(axis=0)
    assert np.allclose(moment, 0.0, atol=1e-9 * mesh.areas.sum() * np.ptp(mesh.vertices, axis=0).max())


def test_mesh_is_port_starboard_symmetric():
    # The shell (below the flat deck, whose planar quads need no mirrored split) is mirror-symmetric.
    mesh = parametric_hull(ParametricHullParameters(100, 16, 5, 10)).mesh()
    c = mesh.vertices[mesh.triangles].mean(axis=1)
    shell = mesh.vertices[mesh.triangles][:, :, 2].min(axis=1) < 10.0 - 1e-9

    def side(mask):
        mask = mask & shell
        rows = np.column_stack([c[mask, 0], np.abs(c[mask, 1]), c[mask, 2], mesh.areas[mask]])
        return sorted(map(tuple, np.round(rows, 8)))

    assert side(c[:, 1] > 1e-9) == side(c[:, 1] < -1e-9)


def test_bad_offsets_are_rejected(tmp_path):
    bad = tmp_path / "bad.csv"
    bad.write_text("x_m,z_m,half_breadth_m\n0,0,abc\n")
    with pytest.raises(ValueError, match="line 2"):
        read_offsets_csv(bad)
    with pytest.raises(ValueError, match="half-breadths must be >= 0"):
        offsets_hull(np.array([0.0, 1.0]), [np.array([0.0, -1.0])] * 2, [np.array([0.0, 1.0])] * 2)


def test_ship_file_with_an_offsets_hull(tmp_path, config_dir):
    import yaml

    from ship_sim_ros.io.ship_file import load_ship
    from ship_sim_ros.physics.vessel.hydrostatics import hydrostatics

    data = yaml.safe_load((config_dir / "ships" / "box_barge.yaml").read_text())
    data["hull"] = {"generator": "offsets", "file": str(config_dir / "hulls" / "box_barge_offsets.csv"),
                    "points": 40}
    path = tmp_path / "offsets_ship.yaml"
    path.write_text(yaml.safe_dump(data))
    hs = hydrostatics(load_ship(path))
    assert hs.volume_m3 == pytest.approx(3000.0, rel=5e-3)
    assert hs.GMt_m == pytest.approx(1.5 + 100 / 36 - 3.0, rel=1e-2)
