"""bipedsim.experiments."""
