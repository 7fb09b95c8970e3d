"""Runs the benchmark's child processes and turns their deaths into rows.

Each task (a mapper or the reference on one dataset, several scenes) runs in
a child (:mod:`.worker`), so a mapper that segfaults, aborts or hangs on a
scene becomes a row saying so (``crashed (SIGSEGV)``, ``timeout``) and the
remaining scenes go on in a fresh child.  The children report every frame;
once a mapper drew a frame of a dataset, a step may take at most
TIMEOUT_FACTOR times its slowest one (scaled by pixel count, at least the
minimum timeout), so a hang costs little.

:func:`probe_display` opens one window in a child before anything else: when
none can be opened, the run stops with one message that says how to get one.
"""

import json
import os
import shlex
import signal
import subprocess
import sys
import threading
import time
from collections import OrderedDict

from ..errors import TetVolumeError

#: Each step may take TIMEOUT_FACTOR times the slowest step so far of the same
#: task (scaled by pixel count), at least the minimum timeout and at most
#: --timeout: a hang (ZSweep with the camera inside the mesh runs for
#: minutes, then segfaults) costs little.
TIMEOUT_FACTOR = 4.0
MIN_TIMEOUT = 20.0  # quick: 10

#: What a child's log says when its X display is unreachable.
X_FAILURES = ("bad X server connection", "cannot open display", "Unable to open display",
              "Could not open display")

XVFB_RUN = "xvfb-run -a -s '-screen 0 1280x1024x24 -noreset'"


class DisplayError(TetVolumeError):
    """No window can be opened (no X display): nothing GL-side can be benchmarked."""


def signal_name(rc):
    try:
        return signal.Signals(-rc).name
    except (ValueError, AttributeError):
        return "signal %d" % -rc


def tail(path, n=1500):
    """The last n bytes of a file, as text ('' if unreadable)."""
    try:
        with open(path, "rb") as f:
            f.seek(0, 2)
            f.seek(max(0, f.tell() - n))
            return f.read().decode("utf-8", "replace")
    except OSError:
        return ""


def short(row):
    """One line on a row, for the progress output."""
    if row.get("status") not in ("ok", "error") or "frame_stats" not in row:
        if "seconds" in row:
            return "%s  %.2f s" % (row.get("status"), row["seconds"])
        return "%s  %s" % (row.get("status"), row.get("reason", ""))
    st = row["frame_stats"]
    return "%s  first %.0f ms, median %s ms" % (
        row["status"], row["first_frame_ms"] or 0,
        "%.1f" % st["median"] if st["median"] is not None else "-")


def display_fix(argv):
    """How to run this benchmark command with a display."""
    return "run it under Xvfb: %s tetvolume bench %s" % (
        XVFB_RUN, " ".join(shlex.quote(a) for a in argv))


class Runner:
    """Launches and watches worker children; one Runner per benchmark run."""

    def __init__(self, out, timeout, verbose=True, min_timeout=MIN_TIMEOUT):
        self.out = out
        self.work = os.path.join(out, "work")
        self.images = os.path.join(out, "images")
        os.makedirs(self.work, exist_ok=True)
        self.timeout = timeout
        self.min_timeout = min_timeout
        self.verbose = verbose
        self.count = 0
        self.display_lost = False  # set when a child lost its X display for good
        self.last_log = None
        self.lock = threading.Lock()
        pkg_parent = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
        self.env = dict(os.environ)
        self.env["PYTHONPATH"] = os.pathsep.join(
            [pkg_parent] + [p for p in self.env.get("PYTHONPATH", "").split(os.pathsep) if p])

    def log(self, *args):
        if self.verbose:
            with self.lock:
                print(*args, flush=True)

    def _limit(self, steps, size, adaptive=True):
        """Seconds the next step (frame) of a scene of size px may take, given the
        steps seen so far."""
        if not steps or not adaptive:
            return self.timeout
        expect = max(sec * (float(size) / fsize) ** 2 for sec, fsize in steps)
        return min(self.timeout, max(self.min_timeout, TIMEOUT_FACTOR * expect))

    def _launch(self, spec, tag):
        with self.lock:
            self.count += 1
            base = os.path.join(self.work, "%03d-%s" % (self.count, tag))
            self.last_log = base + ".log"
        spec = dict(spec, progress=base + ".progress.jsonl", images=self.images, out=self.out)
        with open(base + ".spec.json", "w") as f:
            json.dump(spec, f, indent=1)
        open(spec["progress"], "w").close()
        with open(base + ".log", "w") as logf:
            proc = subprocess.Popen(
                [sys.executable, "-m", "tetvolume.bench", "--worker", base + ".spec.json"],
                stdout=logf, stderr=subprocess.STDOUT, env=self.env, start_new_session=True)
        return proc, spec["progress"], base + ".log"

    def run(self, spec, tag):
        """Run a worker over spec["scenes"], relaunching after a crash or a
        timeout. Returns (events, results: scene id -> row)."""
        remaining = list(spec.get("scenes", []))
        sizes = {sc["id"]: sc["size"] for sc in remaining}
        results, events = OrderedDict(), []
        x_retries = 0
        steps = []  # (seconds, size) of the steps (frames) seen so far
        adaptive = warmup = spec.get("kind") == "mapper"  # references: --timeout per scene
        while True:
            proc, progress, log = self._launch(dict(spec, scenes=remaining, warmup=warmup), tag)
            w = _Watch(self, proc, progress, sizes, steps, adaptive, spec.get("mapper", ""))
            w.follow(results, events)
            remaining = [s for s in remaining if s["id"] not in results]
            if not remaining:
                return events, results
            if w.in_warmup and w.current is None:
                # It died warming up on the small mesh: go on without the warm-up.
                self.log("    (%s died in its warm-up; going on without it)" % tag)
                events.append(dict(event="warmup_failed", log_tail=tail(log)[-800:]))
                warmup = False
                continue
            status, reason = w.verdict()
            log_tail = tail(log)
            if not w.timed_out and any(x in log_tail for x in X_FAILURES):
                # The X server went away (e.g. another xvfb-run on the same display
                # number): not the mapper's fault.  Try again, then say so.
                if x_retries < 2:
                    x_retries += 1
                    self.log("    (the X display failed; retrying)")
                    time.sleep(2.0)
                    continue
                self.display_lost = True
                status, reason = "error (X display)", ("the child lost its X display: "
                                                       "bad X server connection")
            failed = remaining if w.current is None or self.display_lost else [
                s for s in remaining if s["id"] == w.current]
            if w.current is None:  # before any scene (import, data loading): all fail
                reason += " (before the scene started)"
            for s in failed:
                results[s["id"]] = dict(status=status, reason=reason, log_tail=log_tail[-800:],
                                        log=os.path.relpath(log, self.out))
                self.log("    %-26s %-16s %s" % (s["id"], spec.get("mapper", ""), status))
            remaining = [s for s in remaining if s["id"] not in results]
            if not remaining:
                return events, results


class _Watch:
    """Follows one child's progress file until it exits or stalls."""

    def __init__(self, runner, proc, progress, sizes, steps, adaptive, mapper):
        self.runner, self.proc, self.progress = runner, proc, progress
        self.sizes, self.steps, self.adaptive, self.mapper = sizes, steps, adaptive, mapper
        self.current, self.in_warmup, self.timed_out = None, False, False
        self.limit = runner.timeout
        self.rc = None

    def follow(self, results, events):
        started = scene_t0 = time.monotonic()
        offset, buf = 0, ""
        while True:
            rc = self.proc.poll()
            with open(self.progress) as f:
                f.seek(offset)
                buf += f.read()
                offset = f.tell()
            while "\n" in buf:
                line, buf = buf.split("\n", 1)
                if not line.strip():
                    continue
                ev = json.loads(line)
                now = time.monotonic()
                if ev["event"] == "start":
                    self.current, started, scene_t0 = ev["scene"], now, now
                    self.in_warmup = False
                elif ev["event"] == "tick":
                    self.steps.append((now - started, ev["size"]))
                    started = now
                elif ev["event"] == "result":
                    results[ev["scene"]] = ev["row"]
                    ev["row"]["scene_seconds"] = now - scene_t0
                    self.steps.append((now - started, self.sizes.get(ev["scene"], 1)))
                    started = now
                    self.current = None
                    self.runner.log("    %-26s %-16s %s" % (ev["scene"], self.mapper,
                                                          short(ev["row"])))
                else:
                    if ev["event"] == "warmup_start":
                        self.in_warmup = True
                    elif ev["event"] == "warmup":
                        self.in_warmup = False
                    events.append(ev)
                if ev["event"] in ("start", "tick"):
                    self.limit = self.runner._limit(self.steps, self.sizes.get(self.current, 1),
                                                    self.adaptive)
            if rc is not None:
                self.rc = rc
                return
            if time.monotonic() - started > self.limit:
                try:
                    os.killpg(self.proc.pid, signal.SIGKILL)
                except OSError:
                    pass
                self.proc.wait()
                self.timed_out = True
                self.rc = self.proc.returncode
                return
            time.sleep(0.05)

    def verdict(self):
        """(status, reason) of a child that ended before finishing its scenes."""
        runner = self.runner
        if self.timed_out:
            reason = "timeout: no progress for %.0f s" % self.limit
            if self.limit < runner.timeout:
                reason += (" (the limit: %g x the slowest frame so far of this mapper on "
                           "this dataset, scaled by pixel count, at least %g s)"
                           % (TIMEOUT_FACTOR, runner.min_timeout))
            return "timeout", reason
        if self.rc < 0:
            return ("crashed (%s)" % signal_name(self.rc),
                    "the child process died of %s" % signal_name(self.rc))
        if self.rc != 0:
            return "error", "the child process exited with status %d" % self.rc
        return "error", "the child process exited without a result"


def probe_display(runner, argv):
    """The GL strings of a window opened in a child; DisplayError, with the fix,
    when none can be opened."""
    for attempt in range(2):
        events, _ = runner.run(dict(kind="glinfo", scenes=[]), "glinfo")
        gl = next((e["gl"] for e in events if e.get("event") == "glinfo"), None)
        if gl is not None:
            return gl
        log = runner.last_log
        text = tail(log)
        no_x = any(x in text for x in X_FAILURES)
        if no_x and os.environ.get("DISPLAY") and attempt == 0:
            time.sleep(2.0)  # a display that refused one client may take the next
            continue
        break
    if no_x:
        display = os.environ.get("DISPLAY")
        what = ("there is no X display (DISPLAY is not set)" if not display else
                "the X display %s cannot be reached (bad X server connection)" % display)
        raise DisplayError("no OpenGL window can be opened: %s; %s (the probe's log: %s)"
                           % (what, display_fix(argv), log))
    last = [line.strip() for line in text.splitlines() if line.strip()]
    raise DisplayError("no OpenGL window can be opened (the probe's log %s ends: %s)"
                       % (log, last[-1][:300] if last else "nothing"))
