"""Long calls: in the caller's thread (the GIL is released while C runs, as cffi does for every
call), Ctrl-C meanwhile raising the C loop's cancel flag; callbacks that may stop the loop."""
import signal
import threading
import warnings

from ._errors import BeamriderWarning
from ._ffi import ffi, lib

# the value of the cancel flag when a callback stopped the loop (Ctrl-C writes SIGINT's number)
_STOPPED = -1


class Control:
    """The struct br_hooks a C loop takes: its cancel flag, the user's progress callback and the
    library's warnings. The callback returning True raises the flag (the run stops with status
    interrupted); an exception in it raises the flag too and is raised again once the C call has
    returned, as the warnings are issued then (beamrider.BeamriderWarning).

    `arguments(unit, done, total)` turns the library's progress into the callback's arguments:
    (done, total) by default, whole numbers unless the unit is seconds."""

    def __init__(self, progress=None, arguments=None):
        self.cancel = ffi.new("sig_atomic_t *")
        self.progress = progress
        self.arguments = arguments or _counts
        self.error = None
        self.keyboard = False  # stopped by Ctrl-C or a KeyboardInterrupt in a callback
        self.warnings = []
        self._progress_cb = ffi.NULL
        if progress is not None:
            self._progress_cb = ffi.callback(
                "void(*)(void *, const char *, double, double)",
                lambda ctx, unit, done, total: self.report(
                    *self.arguments(ffi.string(unit).decode(), done, total)))
        self._warning_cb = ffi.callback("void(*)(void *, const char *)",
                                        lambda ctx, text: self.warnings.append(
                                            ffi.string(text).decode()))

    def hooks(self):
        """The fields of a struct br_hooks (as a dict for ffi.new or a struct's member)."""
        return {"ctx": ffi.NULL, "progress": self._progress_cb, "warning": self._warning_cb,
                "cancel": self.cancel}

    def report(self, *args):
        if self.progress is None or self.cancel[0]:
            return
        try:
            if self.progress(*args):
                self.cancel[0] = _STOPPED
        except KeyboardInterrupt:
            self.keyboard = True
            self.cancel[0] = _STOPPED
        except BaseException as e:  # noqa: B902 - handed back to the caller after the call
            self.error = e
            self.cancel[0] = _STOPPED

    def run(self, call):
        """call() here and now. From the main thread with Python's own Ctrl-C handler in
        place, Ctrl-C meanwhile raises the cancel flag instead (Python's handler could not run
        before the C loop returned), the loop stops and the call ends as interrupted. Another
        handler, or another thread, is left as it is: it sees Ctrl-C once the call returns."""
        catch = (threading.current_thread() is threading.main_thread()
                 and signal.getsignal(signal.SIGINT) is signal.default_int_handler
                 and lib.br_cancel_on_sigint(self.cancel) == 0)
        try:
            return call()
        finally:
            if catch:
                lib.br_cancel_on_sigint_end()
                if self.cancel[0] == signal.SIGINT:
                    self.keyboard = True

    def raise_pending(self):
        """The warnings the call gave, then the callback's exception, if any."""
        for text in self.warnings:
            warnings.warn(text, BeamriderWarning, stacklevel=3)
        self.warnings = []
        if self.error is not None:
            raise self.error


def _counts(unit, done, total):
    if unit == "s":
        return done, total
    return int(done), int(total)
