"""Execution: the step-cycle executive, the progress monitor and the run report."""
