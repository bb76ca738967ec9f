"""The footstep search budget: wall-clock seconds or node expansions, exactly one of them."""

from __future__ import annotations

from dataclasses import dataclass

from bipedsim.errors import OptionsError


@dataclass(frozen=True)
class SearchBudget:
    """How long one footstep search may run.

    An expansion budget means no wall-clock cap at all: the search then does not depend on the machine's speed.

    Attributes:
        seconds: wall-clock budget [s], or None.
        expansions: node expansion budget, or None.
    """

    seconds: float | None = None
    expansions: int | None = None

    def __post_init__(self) -> None:
        if (self.seconds is None) == (self.expansions is None):
            raise OptionsError("a search budget is either seconds or expansions, exactly one of them")
        if self.seconds is not None and not self.seconds > 0:
            raise OptionsError(f"budget seconds must be positive, got {self.seconds}")
        if self.expansions is not None and self.expansions < 1:
            raise OptionsError(f"budget expansions must be at least 1, got {self.expansions}")

    @classmethod
    def of_seconds(cls, seconds: float) -> SearchBudget:
        return cls(seconds=seconds)

    @classmethod
    def of_expansions(cls, expansions: int) -> SearchBudget:
        return cls(expansions=expansions)

    def scaled(self, factor: float) -> SearchBudget:
        """The budget times ``factor`` (expansions rounded down)."""
        if self.expansions is not None:
            return SearchBudget(expansions=max(1, int(self.expansions * factor)))
        assert self.seconds is not None
        return SearchBudget(seconds=self.seconds * factor)
