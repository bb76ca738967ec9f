"""The robot: its description file and the kinematic URDF biped."""
