"""bipedsim.maps."""
