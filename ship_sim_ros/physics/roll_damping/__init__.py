"""Viscous roll damping: the Ikeda components, the simplified (Kawahara) regression and the force model."""
