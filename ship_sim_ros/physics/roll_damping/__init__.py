"""Viscous roll damping: the Ikeda components (ikeda), the simplified Kawahara regression (kawahara) and the force
model with its construction from a ship's specification (force)."""
