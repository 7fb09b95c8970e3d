"""Reads one run_scaling.sh run's log (stdin): prints scaling.py's lines,
each rank's peak memory, the redistributions ParaView logged, and per rank
the medians over the later frames of IceT's times (ICET_RENDER_TIME: the
rank's own render and read-back; ICET_COMPOSITE_TIME: the compositing,
ICET_BLEND_TIME and ICET_COLLECT_TIME within it)."""
import re
import statistics
import sys

TIME = re.compile(r"\[([^\]]*?)\s*\].*\b(ICET_[A-Z_]+_TIME): ([0-9.eE+-]+)")
REDIST = re.compile(r"([0-9.]+) s: Using ordered compositing w/ data redistribution"
                    r"|([0-9.]+) s: regenerate kd-tree")

per_rank = {}
for line in sys.stdin:
    if line.startswith("scaling:") or "Traceback" in line or "Error" in line:
        print(line.rstrip())
        continue
    m = REDIST.search(line)
    if m and float(m.group(1) or m.group(2)) >= 0.1:
        print("redistribution:", line.strip()[:160])
        continue
    m = TIME.search(line)
    if m:
        rank, key, value = m.group(1), m.group(2), float(m.group(3))
        per_rank.setdefault(rank, {}).setdefault(key, []).append(value)
for rank in sorted(per_rank):
    # The first frame's times are each rank's first value; the rest are
    # the later frames.
    parts = []
    for key in ("ICET_RENDER_TIME", "ICET_BUFFER_READ_TIME", "ICET_COMPOSITE_TIME",
                "ICET_BLEND_TIME", "ICET_COLLECT_TIME"):
        values = per_rank[rank].get(key, [])
        later = values[1:] or values
        if later:
            parts.append("%s %.3f" % (key[5:-5].lower(), statistics.median(later)))
    print("icet %s (median of %d later frames, s): %s"
          % (rank, max(len(v) for v in per_rank[rank].values()) - 1, ", ".join(parts)))
