"""Hull geometry: sections and the triangle mesh (hull), the section geometry of the strip-wise methods (sections)
and the pressure integrator over the wetted part of the mesh (wetted_surface)."""
