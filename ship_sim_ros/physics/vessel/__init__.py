"""The ship as typed specifications (mass, appendages, manoeuvring data) and its hydrostatics."""
