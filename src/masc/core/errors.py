"""The project's error types.

Every error a user can cause (a bad scenario field, a corrupt file, a missing camera) is a :class:`MascError`.
The CLI turns it into one clear message and exit code 2; anything else is a bug and keeps its traceback.
"""

from __future__ import annotations

from dataclasses import dataclass


class MascError(Exception):
    """Base class of the errors a user can cause and fix."""


@dataclass(frozen=True)
class Problem:
    """One thing wrong with an input: where (file, field or line) and why."""

    source: str
    location: str
    reason: str

    def __str__(self) -> str:
        where = f"{self.source}: {self.location}" if self.location else self.source
        return f"{where}: {self.reason}"


class ScenarioError(MascError):
    """A scenario (or legacy parameter file) is invalid; carries one :class:`Problem` per fault."""

    def __init__(self, problems: list[Problem]):
        if not problems:
            raise ValueError("ScenarioError needs at least one problem")
        self.problems = list(problems)
        super().__init__("\n".join(str(p) for p in self.problems))

    @classmethod
    def single(cls, source: str, location: str, reason: str) -> ScenarioError:
        return cls([Problem(source, location, reason)])


class InputFileError(MascError):
    """A data file (image, video, schedule, classifier) is missing, unreadable or corrupt."""


class DeviceError(MascError):
    """A device (camera, server socket) could not be opened."""


class ProtocolError(MascError):
    """A message on a wire protocol does not follow its grammar."""


class OutputError(MascError):
    """An output path cannot be written without replacing something the user owns."""
