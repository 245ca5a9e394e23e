"""Immersed section properties by Green's theorem: box, triangle and a section that is not monotone in z."""

import numpy as np
import pytest

from ship_sim_ros.physics.geometry.hull import Hull, box_hull


def test_box_sections_at_a_draught():
    sections = box_hull(100.0, 10.0, 10.0, n_sections=5).immersed_sections(3.0)
    np.testing.assert_allclose(sections.breadth, 10.0)
    np.testing.assert_allclose(sections.draught, 3.0)
    np.testing.assert_allclose(sections.area, 30.0)
    np.testing.assert_allclose(sections.centroid_depth, 1.5)


def test_v_section_and_a_trimmed_waterline():
    # V section y = z/2 from the keel to z = 4: at waterline h, B = h, S = h^2/2, centroid h/3 below the waterline.
    z = np.linspace(0.0, 4.0, 9)
    hull = Hull(np.array([0.0, 1.0]), np.tile(z / 2, (2, 1)), np.tile(z, (2, 1)))
    sections = hull.immersed_sections(np.array([2.0, 3.0]))
    np.testing.assert_allclose(sections.breadth, [2.0, 3.0])
    np.testing.assert_allclose(sections.area, [2.0, 4.5])
    np.testing.assert_allclose(sections.centroid_depth, [2.0 / 3.0, 1.0])


def test_section_with_tumblehome_below_the_waterline():
    # Out to y = 2 at z = 1, back in to y = 1 at z = 3 (not monotone in y): area by Green's theorem.
    y = np.array([0.0, 2.0, 2.0, 1.0, 1.0])
    z = np.array([0.0, 0.0, 1.0, 3.0, 5.0])
    hull = Hull(np.array([0.0, 1.0]), np.tile(y, (2, 1)), np.tile(z, (2, 1)))
    sections = hull.immersed_sections(4.0)
    # Half-area: 2 x 1 (rectangle) + trapezoid from y 2 to 1 over z 1..3 (3) + 1 x 1 above = 6.
    assert sections.area[0] == pytest.approx(12.0)
    assert sections.breadth[0] == pytest.approx(2.0)
    assert sections.draught[0] == pytest.approx(4.0)


def test_dry_station_gives_zeros():
    sections = box_hull(10.0, 2.0, 2.0, n_sections=3).immersed_sections(np.array([1.0, -1.0, 1.0]))
    assert sections.area[1] == 0.0 and sections.breadth[1] == 0.0 and sections.draught[1] == 0.0
