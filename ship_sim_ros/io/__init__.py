"""Reading and validating files: YAML with one-line errors, ship files and scenarios.

Physics takes typed objects only."""
