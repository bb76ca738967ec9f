"""bipedsim.planning."""
