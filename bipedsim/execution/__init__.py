"""bipedsim.execution."""
