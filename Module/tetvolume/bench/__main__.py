"""``python -m tetvolume.bench ARGS``: the same as ``tetvolume bench ARGS``."""

import sys

from ..errors import TetVolumeError
from .command import main

try:
    sys.exit(main(sys.argv[1:]))
except TetVolumeError as exc:
    print("tetvolume bench: error: %s" % " ".join(str(exc).split()), file=sys.stderr)
    sys.exit(1)
