"""Compiled (numba) kernels of the planners: the heap, grid searches, foothold evaluation, the footstep A* loop.

Nothing here knows about configuration classes: kernels take arrays and plain records.
"""
