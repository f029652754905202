"""cohesiveFoam study tool: case handling, run summaries and regime maps."""

__version__ = "0.1.0"
