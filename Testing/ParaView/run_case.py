"""One ParaView test case (a ctest entry): render with the TetVolume plugin
in pvbatch / pvserver and check the pictures.

python run_case.py CASE --build BUILD_PARAVIEW --data DATA_DIR [options]

Cases:
  serial      pvbatch, 1 rank: each camera against the exact reference
              (vtkTetVolumeReference of our VTK 9.1 build, in this Python)
              and against the reviewed baseline, within --tolerance.
  mpi         pvbatch on --ranks ranks and on 1 rank: every pixel within
              --tolerance.
  clientserver pvserver and a pvpython client in a network namespace of
              their own (only 127.0.0.1 exists there; ParaView 5.11's
              pvserver has no --bind-address), on a free port: the picture
              against the reference.
  badinput    pvbatch on --ranks ranks, each bad input of bad_input.py: one
              clear message, no crash, no hang.

Every ParaView process runs under its own Xvfb (xvfb-run -a) and a timeout,
inside build-paraview/pv-run (see scripts/setup-paraview.sh).
"""
import argparse
import json
import os
import shutil
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import compare  # noqa: E402

XVFB = ["xvfb-run", "-a", "-s", "-screen 0 1280x1024x24 -noreset"]
MPI = ["mpiexec", "--allow-run-as-root", "--oversubscribe"]
SCALARS = dict(lox="VelocityMagnitude", bluntfin="Density", post="Pressure", spx="scalars")


def log(*a):
    print("run_case:", *a, flush=True)


def run(cmd, timeout, env=None):
    log("$", " ".join(cmd))
    t0 = time.time()
    try:
        p = subprocess.run(cmd, timeout=timeout, env=env, stdout=subprocess.PIPE,
                           stderr=subprocess.STDOUT, text=True)
    except subprocess.TimeoutExpired as e:
        out = e.stdout or ""
        out = out.decode() if isinstance(out, bytes) else out
        sys.stdout.write(out[-4000:])
        raise SystemExit("run_case: timed out after %d s" % timeout)
    sys.stdout.write(p.stdout[-6000:])
    log("(%.1f s, exit %d)" % (time.time() - t0, p.returncode))
    return p


def env_mpi():
    env = dict(os.environ)
    env.update(OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1",
               OMPI_MCA_rmaps_base_oversubscribe="1")
    return env


class Case:
    def __init__(self, args):
        self.a = args
        self.build = os.path.abspath(args.build)
        self.pvrun = os.path.join(self.build, "pv-run")
        self.plugin = os.path.join(self.build, "build", "lib", "paraview-5.11", "plugins",
                                   "TetVolume", "TetVolume.so")
        self.mesh = os.path.join(self.build, "meshes", args.mesh + ".vtu")
        self.out = os.path.abspath(args.out)
        shutil.rmtree(self.out, ignore_errors=True)
        os.makedirs(self.out)
        for path in (self.pvrun, self.plugin):
            if not os.path.exists(path):
                raise SystemExit("run_case: %s is missing (make paraview)" % path)
        if not os.path.exists(self.mesh):
            run([sys.executable, os.path.join(HERE, "make_meshes.py"), args.data,
                 os.path.dirname(self.mesh), args.mesh], 300)

    def render_args(self, out, cameras):
        return [os.path.join(HERE, "pv_render.py"), "--plugin", self.plugin, "--mesh", self.mesh,
                "--scalars", SCALARS[self.a.mesh], "--mapper", self.a.mapper,
                "--cameras", cameras, "--size", str(self.a.size), "--out", out]

    def pvbatch(self, ranks, out, cameras, extra=()):
        launcher = [] if ranks == 1 else MPI + ["-n", str(ranks)]
        cmd = [self.pvrun] + XVFB + ["timeout", str(self.a.timeout)] + launcher + \
            ["pvbatch"] + self.render_args(out, cameras) + list(extra)
        p = run(cmd, self.a.timeout + 30, env_mpi())
        check_output(p)
        return p

    def reference(self, camera_json, png):
        run([sys.executable, os.path.join(HERE, "reference.py"), "--mesh", self.mesh,
             "--camera", camera_json, "--out", png], 600).check_returncode()

    def check(self, a, b, what, failures, tolerance=None):
        tolerance = self.a.tolerance if tolerance is None else tolerance
        r = compare.compare(a, b, tolerance)
        if "reason" in r:
            failures.append("%s: %s" % (what, r["reason"]))
            return
        compare_image = a[:-4] + "-diff-" + what.split()[0] + ".png"
        from PIL import Image
        import numpy as np
        Image.fromarray(np.clip(r["diff"] * 16, 0, 255).astype(np.uint8)).save(compare_image)
        log("%s: worst %d/255, %d pixels over %d/255 (%d lit)"
            % (what, r["worst"], r["over"], tolerance, r["lit"]))
        if r["lit"] < self.a.size * self.a.size // 20:
            failures.append("%s: only %d lit pixels" % (what, r["lit"]))
        if not r["ok"]:
            failures.append("%s: worst %d/255 at %d pixels over %d/255"
                            % (what, r["worst"], r["over"], tolerance))

    def serial(self):
        out = os.path.join(self.out, "render")
        self.pvbatch(self.a.ranks, out, self.a.cameras)
        failures = []
        for cam in self.a.cameras.split(","):
            stem = os.path.join(out, "%s-%s" % (self.a.mapper, cam))
            ref = stem + "-reference.png"
            self.reference(stem + ".json", ref)
            self.check(stem + ".png", ref, "reference %s" % cam, failures,
                       self.a.reference_tolerance)
            name = "ParaView-%s-%s-%s-%d.png" % (self.a.mesh, self.a.mapper, cam, self.a.size)
            base = os.path.join(self.a.baselines, name)
            if os.path.exists(base):
                self.check(stem + ".png", base, "baseline %s" % cam, failures)
            else:
                failures.append("no baseline %s (candidate: %s)" % (base, stem + ".png"))
        return failures

    def mpi(self):
        one, many = os.path.join(self.out, "ranks1"), os.path.join(self.out, "ranks%d" % self.a.ranks)
        shade = ["--shade"] if self.a.shade else []
        self.pvbatch(1, one, self.a.cameras, shade)
        self.pvbatch(self.a.ranks, many, self.a.cameras, shade)
        failures = []
        if self.a.shade:
            # Shading must show: the unshaded picture differs.
            plain = os.path.join(self.out, "unshaded")
            self.pvbatch(1, plain, self.a.cameras)
            for cam in self.a.cameras.split(","):
                name = "%s-%s.png" % (self.a.mapper, cam)
                r = compare.compare(os.path.join(one, name), os.path.join(plain, name), 2)
                log("shaded vs unshaded %s: worst %d/255" % (cam, r.get("worst", -1)))
                if not r.get("worst", 0) > 20:
                    failures.append("shaded vs unshaded %s: no difference" % cam)
        for cam in self.a.cameras.split(","):
            name = "%s-%s.png" % (self.a.mapper, cam)
            self.check(os.path.join(many, name), os.path.join(one, name),
                       "%d-vs-1-ranks %s" % (self.a.ranks, cam), failures)
        return failures

    def clientserver(self):
        out = os.path.join(self.out, "render")
        script = os.path.join(HERE, "clientserver.sh")
        cmd = [self.pvrun, "unshare", "-n", "/bin/sh", script, str(self.a.timeout)] + \
            self.render_args(out, self.a.cameras)
        p = run(cmd, 2 * self.a.timeout + 60)
        check_output(p)
        failures = []
        if "Accepting connection" not in p.stdout or "Client connected" not in p.stdout:
            failures.append("the server did not report the client's connection")
        for cam in self.a.cameras.split(","):
            stem = os.path.join(out, "%s-%s" % (self.a.mapper, cam))
            ref = stem + "-reference.png"
            self.reference(stem + ".json", ref)
            self.check(stem + ".png", ref, "reference %s" % cam, failures,
                       self.a.reference_tolerance)
        return failures

    def badinput(self):
        launcher = [] if self.a.ranks == 1 else MPI + ["-n", str(self.a.ranks)]
        failures = []
        cases = json.loads(subprocess.check_output(
            [sys.executable, os.path.join(HERE, "bad_input.py"), "--list"], text=True))
        for name, want in cases.items():
            if self.a.cases and name not in self.a.cases.split(","):
                continue
            out = os.path.join(self.out, name)
            cmd = [self.pvrun] + XVFB + ["timeout", str(self.a.timeout)] + launcher + \
                ["pvbatch", os.path.join(HERE, "bad_input.py"), "--plugin", self.plugin,
                 "--case", name, "--mesh", self.mesh, "--out", out]
            p = run(cmd, self.a.timeout + 30, env_mpi())
            if p.returncode != 0:
                failures.append("%s: exit %d (crash or hang)" % (name, p.returncode))
                continue
            failures += badinput_check(name, want, p.stdout, self.a.ranks)
            if want.get("match_one_rank") and self.a.ranks > 1:
                one = out + "-ranks1"
                i = cmd.index("pvbatch")
                run(cmd[:i - len(launcher)] + cmd[i:-1] + [one], self.a.timeout + 30,
                    env_mpi()).check_returncode()
                for png in ("cast.png", "projection.png"):
                    self.check(os.path.join(out, png), os.path.join(one, png),
                               "%s %d-vs-1-ranks %s" % (name, self.a.ranks, png), failures)
        return failures


def badinput_check(name, want, text, ranks):
    """bad_input.py's verdicts (see its CASES): the message, once per rank
    and problem, on every rank or on one at least; no error where none is
    expected; the volume drawn where it must be."""
    failures = []
    expected = want["message"]
    lines = [line for line in text.splitlines() if expected and expected in line]
    if expected and not lines:
        failures.append("%s: no message %r" % (name, expected))
    elif expected:
        said = [r for r in range(ranks) if any("on rank %d of %d" % (r, ranks) in line
                                               for line in lines)] if ranks > 1 else [0]
        # Once per rank and input: Show, then ColorBy, give new data.
        if len(lines) > 2 * ranks:
            failures.append("%s: %r said %d times on %d ranks" % (name, expected, len(lines), ranks))
        elif want["ranks"] == "all" and len(said) != ranks:
            failures.append("%s: %r said by ranks %s of %d, not all" % (name, expected, said, ranks))
        else:
            log("%s: %r said %d times, by ranks %s" % (name, expected, len(lines), said))
    elif " ERR| " in text:
        failures.append("%s: an error where none was expected" % name)
    lit = [int(line.split()[2]) for line in text.splitlines() if line.startswith("bad_input: lit ")]
    if want["lit"] and (len(lit) != 2 or min(lit) == 0):
        failures.append("%s: the volume was not drawn (lit pixels %s)" % (name, lit))
    if "bad_input: done" not in text:
        failures.append("%s: the script did not finish" % name)
    return failures


def check_output(p):
    bad = [line for line in p.stdout.splitlines()
           if "Segmentation fault" in line or "Traceback" in line or "core dumped" in line]
    if p.returncode != 0 or bad:
        raise SystemExit("run_case: ParaView failed (exit %d) %s" % (p.returncode, bad[:3]))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("case", choices=["serial", "mpi", "clientserver", "badinput"])
    ap.add_argument("--build", required=True)
    ap.add_argument("--data", required=True)
    ap.add_argument("--baselines", default=os.path.join(HERE, "..", "Data", "Baseline"))
    ap.add_argument("--out", required=True)
    ap.add_argument("--mesh", default="lox")
    ap.add_argument("--mapper", default="raycast")
    ap.add_argument("--cameras", default="oblique,parallel,closeup,inside")
    ap.add_argument("--size", type=int, default=128)
    ap.add_argument("--ranks", type=int, default=1)
    ap.add_argument("--tolerance", type=int, default=2,
                    help="between ParaView pictures (baselines, 1 vs N ranks)")
    ap.add_argument("--reference-tolerance", type=int, default=2,
                    help="against the exact reference")
    ap.add_argument("--timeout", type=int, default=400)
    ap.add_argument("--cases", default="", help="badinput: these cases only (comma-separated)")
    ap.add_argument("--shade", action="store_true",
                    help="mpi: with ParaView's Shade property on (and unshaded must differ)")
    args = ap.parse_args()
    t0 = time.time()
    case = Case(args)
    failures = getattr(case, args.case)()
    log("%s took %.0f s" % (args.case, time.time() - t0))
    for f in failures:
        log("FAIL:", f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
