"""The ego ADS: a pure planner from a percept and the effective parameters to a command."""
