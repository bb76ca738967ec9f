"""Step stage: the biped steps to the first foothold of the plan (the kinematic URDF posed along the swing)."""

from __future__ import annotations

import logging
from dataclasses import dataclass, field

from bipedsim.execution.intents import Escalate, Fail, Intent
from bipedsim.planning.footsteps import Foothold, FootstepPlan, PlanStatus, Stance
from bipedsim.robot.biped import BipedPose, KinematicBiped
from bipedsim.sensing.tiled_heightmap import AnyHeightMap

log = logging.getLogger(__name__)


@dataclass(frozen=True)
class StepResult:
    """One step, or none.

    Attributes:
        stance: the stance after the step (the old one without a step).
        executed: the foothold stepped to, or None.
        poses: the biped poses of the step, ``frames_per_step`` of them (empty without a step).
        swing_lift_m: the swing foot's lift [m] (None without a step).
        intents: ``Fail("start_invalid")`` when the very first plan says the start stance is invalid;
            ``Escalate``/``Fail("kinematically_infeasible")`` when a leg cannot reach its sole target during
            the step (within 1 cm and 2 degrees); the stance is then left as it was.
    """

    stance: Stance
    executed: Foothold | None = None
    poses: list[BipedPose] = field(default_factory=list)
    swing_lift_m: float | None = None
    intents: tuple[Intent, ...] = ()


class StepStage:
    """Executes the first foothold of a plan on the biped.

    Args:
        biped: the kinematic biped in the scene.
        frames_per_step: biped poses produced per step (1 = only the landing pose).
    """

    def __init__(self, biped: KinematicBiped, frames_per_step: int = 1) -> None:
        self.biped = biped
        self.frames_per_step = max(1, frames_per_step)

    def __call__(self, plan: FootstepPlan, stance: Stance, heightmap: AnyHeightMap, steps_taken: int) -> StepResult:
        """Step from ``stance`` to the plan's first foothold over ``heightmap`` (``steps_taken`` so far)."""
        if plan.status == PlanStatus.START_INVALID and steps_taken == 0:
            return StepResult(stance, intents=(Fail("start_invalid"),))
        if not plan.footholds:
            return StepResult(stance)
        executed = plan.footholds[0]
        stance_foot = stance.right if executed.side == "left" else stance.left
        swing_from = stance.left if executed.side == "left" else stance.right
        poses = self.biped.step_poses(stance_foot, swing_from, executed, heightmap, self.frames_per_step)
        self.biped.apply(poses[-1])
        if not all(pose.reachable for pose in poses):
            # the legs cannot put the feet where the plan says: never walk on silently with a wrong pose
            bad = next(i for i, pose in enumerate(poses) if not pose.reachable)
            log.warning("step to %s is kinematically infeasible (pose %d of %d)", executed, bad + 1, len(poses))
            data = {"foothold": [round(float(v), 4) for v in (executed.x_m, executed.y_m, executed.z_m,
                                                               executed.yaw_rad)],
                    "side": executed.side, "phase": round(poses[bad].phase, 4)}
            return StepResult(stance, intents=(Escalate("kinematically_infeasible", data),
                                               Fail("kinematically_infeasible")))
        return StepResult(stance.after(executed), executed, poses, self.biped.last_lift_m)
