"""Execution: the step-cycle executive (a loop over the stages in ``stages/``), the intents stages and world events
return, the recorder that builds the run report, the progress monitor and the run options."""
