"""Hull geometry: sections, the triangle mesh and the immersed-section properties."""
