"""The sea: regular and irregular Airy wave fields, wave spectra and the encounter helpers."""
