"""The exceptions of rheodem: the command line's exit codes as Python exceptions (docs/python.md).

exit 2 -> InputError, 3 -> NumericalError, 4 -> OutputError, 130 -> KeyboardInterrupt,
any other non-zero code -> RheodemError. Each carries the message the command line prints
after "error: " (str(e)), the exit code (e.code) and everything the call wrote to stderr (e.log).
"""


class RheodemError(Exception):
    """A rheodem call failed; the base of InputError, NumericalError and OutputError."""

    code = 1

    def __init__(self, message, log=""):
        super().__init__(message)
        self.log = log


class InputError(RheodemError, ValueError):
    """Bad input (exit 2): the message names the file, key or line, the value and what is allowed."""

    code = 2


class NumericalError(RheodemError):
    """A numerical failure of the run (exit 3): the run directory holds a diagnostic snapshot."""

    code = 3


class OutputError(RheodemError, OSError):
    """A file could not be written (exit 4): the message names the file and the reason."""

    code = 4


_BY_CODE = {2: InputError, 3: NumericalError, 4: OutputError}


def raise_for(code, message, log=""):
    """Raises the exception of exit code `code` (nothing for 0)."""
    if code == 0:
        return
    if code == 130:
        raise KeyboardInterrupt(message or "interrupted")
    cls = _BY_CODE.get(code, RheodemError)
    e = cls(message, log)
    if cls is RheodemError:
        e.code = code
    raise e
