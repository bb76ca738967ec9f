"""Worlds: the YAML world format, building geometry (trimesh) and the PyBullet scene."""
