"""Sensing: the 2.5D height map and the raycast sensor that fills it."""
