"""Errors of the library as Python exceptions."""
from ._ffi import ffi, lib


class BeamriderError(Exception):
    """A failure the library reported: its status and, where known, the input (`field`), the
    file and line it came from, and the library's message."""

    def __init__(self, status, message, field="", file="", line=0):
        self.status = status
        self.status_name = ffi.string(lib.br_status_string(status)).decode()
        self.message = message
        self.field = field
        self.file = file
        self.line = line
        where = f"{file}:{line}: " if file and line else (f"{file}: " if file else "")
        super().__init__(where + message)


class InputError(BeamriderError, ValueError):
    """An input value or file is malformed or physically impossible."""


class UnknownParameter(InputError, KeyError):
    """A parameter name that the table does not know."""

    def __str__(self):
        return self.args[0]


class CannotLevitate(InputError):
    """The beam cannot hold the vehicle up at the null state."""


class Unsupported(BeamriderError):
    """A valid input this version does not handle."""


class FileError(BeamriderError, OSError):
    """A file could not be read or written."""


class Interrupted(KeyboardInterrupt):
    """Ctrl-C (or a KeyboardInterrupt raised in a callback) stopped a run. The C loop stopped
    cleanly first; `result` holds what was done (a simulation's rows so far), or None."""

    def __init__(self, result=None):
        super().__init__("interrupted")
        self.result = result


class BeamriderWarning(UserWarning):
    """Something the C library says that does not stop the computation (rows that alias the
    fastest mode, ...)."""


_CLASSES = {
    lib.BR_ERR_INPUT: InputError,
    lib.BR_ERR_CANNOT_LEVITATE: CannotLevitate,
    lib.BR_ERR_UNSUPPORTED: Unsupported,
    lib.BR_ERR_IO: FileError,
}


def error_from(status, err, provenance=None):
    """The exception for a failed call's status and its `struct br_error *`."""
    if provenance is not None and err.field[0] != b"\0" and err.line == 0:
        lib.br_provenance_locate(provenance, err)
    message = ffi.string(err.message).decode(errors="replace")
    field = ffi.string(err.field).decode(errors="replace")
    if not message:
        message = ffi.string(lib.br_status_string(status)).decode()
    if status == lib.BR_ERR_INPUT and message.startswith("unknown parameter"):
        cls = UnknownParameter
    else:
        cls = _CLASSES.get(status, BeamriderError)
    return cls(status, message, field, ffi.string(err.file).decode(errors="replace"),
               err.line)


def check(status, err, provenance=None):
    if status != lib.BR_OK:
        raise error_from(status, err, provenance)


def made(ctype, create, free, *args):
    """What a C constructor `create(*args, &out, err)` makes, as a `ctype *` that `free`
    releases when Python lets it go; its error as an exception."""
    out = ffi.new(ctype + " **")
    err = ffi.new("struct br_error *")
    check(create(*args, out, err), err)
    return ffi.gc(out[0], free)
