"""Remove the venv's own copies of matplotlib and of what pip installed with it.

The project uses Debian's python3-matplotlib (seen through the venv's
--system-site-packages).  A pip matplotlib in the venv next to it breaks
mpl_toolkits (Debian's regular package hides the pip copy's namespace one),
and every import warns about "multiple versions of Matplotlib".  Only
distributions inside the venv are touched.
"""

import importlib.metadata as md
import subprocess
import sys
import sysconfig

# numpy too: the pip matplotlib pulled a numpy 2 into older venvs, which then
# shadows Debian's numpy 1.24 that Debian's matplotlib and VTK are built for.
MIXED = {"matplotlib", "contourpy", "cycler", "fonttools", "kiwisolver", "numpy", "pillow",
         "pyparsing", "python-dateutil"}

site = sysconfig.get_paths()["purelib"]
here = sorted({d.metadata["Name"] for d in md.distributions(path=[site])
               if d.metadata["Name"].lower() in MIXED})
if here:
    print("setup: removing the venv's own copies of Debian's", ", ".join(here))
    subprocess.check_call([sys.executable, "-m", "pip", "uninstall", "-y", "-q", *here])
