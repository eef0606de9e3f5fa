"""Report layer: rows, CLI tables and JSON assembled from what the physics returns.

Import the modules directly, e.g. ``from suspension.report import system``."""
