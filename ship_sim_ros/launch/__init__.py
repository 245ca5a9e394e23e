"""Process launchers: the demo (simulator, autopilot and recorder as three processes)."""
