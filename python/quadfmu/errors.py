"""Exception types raised by quadfmu (the CLI turns each into a one-line message)."""

from __future__ import annotations

STATUS_LABELS: tuple[str, ...] = ("OK", "Warning", "Discard", "Error", "Fatal", "Pending")


def status_label(status: int) -> str:
    """Human-readable name of an fmi2Status value."""
    return STATUS_LABELS[status] if 0 <= status < len(STATUS_LABELS) else f"status {status}"


class QuadFmuError(Exception):
    """Base class of every error this package reports to the user."""


class FmuFileError(QuadFmuError):
    """A file that is missing, not an FMU, the wrong model, or whose binary will not load."""


class ParameterError(QuadFmuError):
    """An assignment names an unknown/ambiguous variable or carries an unparsable value."""


class FmuError(QuadFmuError):
    """An FMI call returned Discard, Error or Fatal.

    Attributes:
        fmu: instance name of the FMU that failed.
        function: the FMI function (and what it was doing).
        status: the fmi2Status returned.
        log_message: the last message the FMU logged through the logger callback, if any.
        time: the communication point at which it happened, if in the loop.
    """

    def __init__(
        self,
        fmu: str,
        function: str,
        status: int,
        log_message: str | None = None,
        time: float | None = None,
    ) -> None:
        self.fmu = fmu
        self.function = function
        self.status = status
        self.log_message = log_message
        self.time = time
        #: True when the loop's own exchange or step failed (a diverged run), False for a value
        #: refused at set-up or by a scheduled change.
        self.in_loop = False
        where = f" at t = {time:.6g} s" if time is not None else ""
        text = f"{fmu}: {function} returned {status_label(status)}{where}"
        if log_message:
            text += f": {log_message}"
        super().__init__(" ".join(text.split()))

    @property
    def is_discard(self) -> bool:
        """True when the FMU refused a value but can go on (fmi2Discard)."""
        return self.status == 2
