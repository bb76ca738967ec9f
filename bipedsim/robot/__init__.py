"""bipedsim.robot."""
