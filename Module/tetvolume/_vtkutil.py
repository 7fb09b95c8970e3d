"""Small VTK helpers: catching VTK's error messages, progress reporting."""

import contextlib
import os
import re
import sys
import tempfile

from vtkmodules.vtkCommonCore import vtkCommand, vtkLogger, vtkOutputWindow, vtkStringOutputWindow


class VTKMessages:
    """What VTK printed (errors, warnings) while a :func:`captured_vtk_messages` block ran."""

    def __init__(self, window):
        self._window = window

    @property
    def text(self):
        return self._window.GetOutput() or ""

    def messages(self, kind=None):
        """The messages, each as (kind, text); kind is 'ERROR', 'WARNING', ... or None for all."""
        out = []
        for block in re.split(r"\n\s*\n", self.text):
            block = block.strip()
            if not block:
                continue
            m = re.match(r"(ERROR|WARNING|Generic Warning|Warning|Debug)?:?\s*(?:In .*?, line \d+\s*)?(.*)",
                         block, re.S)
            level = (m.group(1) or "").upper().replace("GENERIC ", "") or "MESSAGE"
            body = " ".join(m.group(2).split())
            # "vtkDataSetReader (0x55d...): Unrecognized file type" -> the message
            body = re.sub(r"^vtk\w+ \(0x[0-9a-fA-F]+\):\s*", "", body)
            if kind is None or level == kind:
                out.append((level, body))
        return out

    def errors(self):
        return [text for _, text in self.messages("ERROR")]

    def warnings(self):
        return [text for _, text in self.messages("WARNING")]

    def first_error(self, default=""):
        errors = self.errors()
        return errors[0] if errors else default


@contextlib.contextmanager
def captured_vtk_messages(echo=False):
    """Route VTK's error and warning output into a string while the block runs.

    Yields a :class:`VTKMessages`; nothing reaches the terminal: VTK 9.1
    sends each vtkErrorMacro/vtkWarningMacro both to the output window and to
    vtkLogger's stderr sink, so that sink is silenced too, unless ``echo``
    (the benchmark's children keep it, so their logs still show what went
    wrong when one dies).  Both are put back afterwards (the logger to the
    verbosity cutoff it had).
    """
    previous = vtkOutputWindow.GetInstance()
    window = vtkStringOutputWindow()
    vtkOutputWindow.SetInstance(window)
    verbosity = vtkLogger.GetCurrentVerbosityCutoff()
    if not echo:
        vtkLogger.SetStderrVerbosity(vtkLogger.VERBOSITY_OFF)
    try:
        yield VTKMessages(window)
    finally:
        if not echo:
            vtkLogger.SetStderrVerbosity(verbosity)
        vtkOutputWindow.SetInstance(previous)


@contextlib.contextmanager
def captured_c_stderr():
    """Catch what C libraries write straight to file descriptor 2 (the Exodus
    library prints its errors with fprintf).  Yields a list that holds the
    captured text (one string) after the block."""
    captured = []
    try:
        sys.stderr.flush()
        saved = os.dup(2)
    except (OSError, ValueError):  # no real stderr (e.g. under some test runners)
        yield captured
        return
    with tempfile.TemporaryFile(mode="w+b") as tmp:
        os.dup2(tmp.fileno(), 2)
        try:
            yield captured
        finally:
            os.dup2(saved, 2)
            os.close(saved)
            tmp.seek(0)
            captured.append(tmp.read().decode("utf-8", "replace"))


class ProgressPrinter:
    """Print the progress of VTK algorithms (their ProgressEvent) in 25% steps.

    ``printer.watch(algorithm, "reading post.vtk")`` adds an observer; lines go
    to ``stream`` (stdout by default: stderr is kept for error messages).
    """

    def __init__(self, stream=None, enabled=True, step=0.25):
        self.stream = stream if stream is not None else sys.stdout
        self.enabled = enabled
        self.step = step
        self._last = {}

    def watch(self, algorithm, label):
        if not self.enabled:
            return algorithm

        def on_progress(caller, _event):
            fraction = caller.GetProgress()
            last = self._last.get(label, -1.0)
            if fraction >= 1.0 and last >= 1.0:
                return
            if fraction - last >= self.step or (fraction >= 1.0 > last):
                self._last[label] = fraction
                self.say(f"{label}: {100.0 * fraction:3.0f}%")

        algorithm.AddObserver(vtkCommand.ProgressEvent, on_progress)
        return algorithm

    def say(self, text):
        if self.enabled:
            print(text, file=self.stream, flush=True)
