"""Long calls: in a worker thread (the GIL is released while C runs, as cffi does for every
call), so that Ctrl-C in the main thread raises the C loop's cancel flag; callbacks that may
stop the loop."""
import queue
import threading
import warnings

from ._errors import BeamriderWarning
from ._ffi import ffi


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
                self.cancel[0] = 1
        except KeyboardInterrupt:
            self.keyboard = True
            self.cancel[0] = 1
        except BaseException as e:  # noqa: B902 - handed back to the caller after the call
            self.error = e
            self.cancel[0] = 1

    def run(self, call):
        """call() in the worker thread; Ctrl-C meanwhile raises the cancel flag and waits for
        the C loop to stop. From a thread other than the main one, call() runs directly."""
        if threading.current_thread() is not threading.main_thread():
            return call()
        job = _Job(call)
        _worker().put(job)
        # an Event's wait may be resumed after Ctrl-C (an interrupted Thread.join may not)
        while True:
            try:
                job.done.wait()
                break
            except KeyboardInterrupt:
                self.keyboard = True
                self.cancel[0] = 1
        if job.error is not None:
            raise job.error
        return job.value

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


class _Job:
    def __init__(self, call):
        self.call = call
        self.done = threading.Event()
        self.value = self.error = None


def _serve(jobs):
    while True:
        job = jobs.get()
        try:
            job.value = job.call()
        except BaseException as e:  # noqa: B902 - raised again in the caller's thread
            job.error = e
        finally:
            job.done.set()


_jobs = None
_lock = threading.Lock()


def _worker():
    """The one worker thread, started on first use and kept: a thread of its own for every
    call would cost a fresh stack and malloc arena each time (a millisecond a call)."""
    global _jobs
    with _lock:
        if _jobs is None:
            _jobs = queue.SimpleQueue()
            threading.Thread(target=_serve, args=(_jobs,), name="beamrider", daemon=True).start()
    return _jobs
