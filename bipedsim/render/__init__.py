"""Rendering: top-down figures (matplotlib) and offscreen video."""
