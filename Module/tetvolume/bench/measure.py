"""Summaries of measured values, and what a run was measured on (machine, GL)."""

import math
import os
import platform


def _percentile(sorted_values, q):
    pos = (len(sorted_values) - 1) * q
    lo = int(math.floor(pos))
    hi = min(lo + 1, len(sorted_values) - 1)
    a, b = sorted_values[lo], sorted_values[hi]
    if pos == lo or a == b:  # also keeps inf (a PSNR of identical images) from becoming nan
        return a
    return a + (b - a) * (pos - lo)


def summarize(values):
    """Median, min, max and quartiles of a list (None entries ignored)."""
    v = sorted(x for x in values if x is not None)
    if not v:
        return dict(median=None, min=None, max=None, q1=None, q3=None, n=0)
    return dict(median=_percentile(v, 0.5), min=v[0], max=v[-1], q1=_percentile(v, 0.25),
                q3=_percentile(v, 0.75), n=len(v))


def parse_capabilities(text):
    """GL vendor, renderer and version from vtkRenderWindow.ReportCapabilities()."""
    out = {}
    keys = {"OpenGL vendor string:": "vendor", "OpenGL renderer string:": "renderer",
            "OpenGL version string:": "version"}
    for line in (text or "").splitlines():
        for k, name in keys.items():
            if line.strip().startswith(k):
                out[name] = line.split(":", 1)[1].strip()
    return out


def _first_line_value(path, prefix):
    try:
        with open(path) as f:
            for line in f:
                if line.startswith(prefix):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return None


def machine_info():
    """CPU, cores, memory, load, VTK and numpy versions of this machine."""
    info = dict(hostname=platform.node(), platform=platform.platform(),
                python=platform.python_version(), cores=os.cpu_count())
    info["cpu_model"] = (_first_line_value("/proc/cpuinfo", "model name")
                         or platform.processor() or "unknown")
    mem = _first_line_value("/proc/meminfo", "MemTotal:")
    if mem:
        info["memory_gib"] = round(int(mem.split()[0]) / 1048576.0, 1)
    try:
        info["load_average_at_start"] = list(os.getloadavg())
    except OSError:
        pass
    try:
        from vtkmodules.vtkCommonCore import vtkVersion
        info["vtk"] = vtkVersion.GetVTKVersion()
    except ImportError:
        pass
    try:
        import numpy
        info["numpy"] = numpy.__version__
    except ImportError:
        pass
    return info
