#!/usr/bin/env python3
"""Animations for talks, decoded: MP4 (H.264) and WebM (VP9) streams read
back with libavformat by video_check (frame count, exact frame rate, the
first and last frames against the PNG frames the same command draws),
--hold adding the pause, the same bytes twice, a pipe; GIF frame delays
parsed from the file: the rate kept, the warning when it cannot be, and
the hold as a last frame's delay.

    test_video.py JAMSCOPE VIDEO_CHECK
"""
import os
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from png_decode import gif_delays  # noqa: E402

JAM, CHECK = sys.argv[1], sys.argv[2]
problems = []
ROAD = ["--model", "road2d", "--init", "random:rho=0.3,seed=2", "-N", "60", "-K", "3",
        "--steps", "10", "--substeps", "2", "--size", "641x181"]


def expect(ok, what):
    if not ok:
        problems.append(what)


def run(*args, code=0):
    r = subprocess.run([JAM, *map(str, args)], capture_output=True)
    expect(r.returncode == code, f"{args}: exit {r.returncode}: {r.stderr.decode()!r}")
    return r


with tempfile.TemporaryDirectory() as tmp:
    p = lambda name: os.path.join(tmp, name)  # noqa: E731
    os.mkdir(p("frames"))
    run("animate", *ROAD, "-o", p("frames/%03d.png"))
    pngs = sorted(os.listdir(p("frames")))
    expect(len(pngs) == 21, f"{len(pngs)} PNG frames (10 steps x 2 + 1)")
    first, last = p("frames/" + pngs[0]), p("frames/" + pngs[-1])
    # (13 fps with a 0.5 s hold: 6.5 images, rounded half up to 7; 7 fps
    # with 0.3 s: 2.1 -> 2)
    for ext, codec, fps, hold in (("mp4", "h264", 60, 0.5), ("webm", "vp9", 30, 0),
                                  ("mp4", "h264", 24, 2), ("mp4", "h264", 13, 0.5),
                                  ("webm", "vp9", 7, 0.3)):
        out = p(f"v{fps}.{ext}")
        args = ["animate", *ROAD, "--fps", fps, "-o", out]
        if hold:
            args += ["--hold", hold]
        r = run(*args)
        expect(not r.stderr, f"{ext}: the libraries printed {r.stderr[:200]!r}")
        frames = 21 + int(hold * fps + 0.5)
        c = subprocess.run([CHECK, out, codec, str(fps), str(frames), first, last],
                           capture_output=True, text=True)
        expect(c.returncode == 0, f"{ext} {fps} fps hold {hold}: {c.stdout}{c.stderr}")
        again = p(f"again.{ext}")
        run(*args[:-2 - (2 if hold else 0)], "-o", again, *(["--hold", hold] if hold else []))
        expect(open(out, "rb").read() == open(again, "rb").read(), f"{ext}: two runs differ")
    # Through a pipe: a fragmented MP4 that still decodes.
    r = subprocess.run([JAM, "animate", *ROAD, "-o", "-", "--format", "mp4"], capture_output=True)
    expect(r.returncode == 0 and r.stdout[4:8] == b"ftyp", "MP4 to a pipe")
    with open(p("piped.mp4"), "wb") as f:
        f.write(r.stdout)
    c = subprocess.run([CHECK, p("piped.mp4"), "h264", "25", "21", first, last],
                       capture_output=True, text=True)
    expect(c.returncode == 0, f"piped MP4: {c.stdout}")

    # GIF: 25 fps is 4/100 s exactly, no warning; 60 cannot be and says so.
    r = run("animate", *ROAD, "--fps", 25, "--hold", 1.5, "-o", p("a.gif"))
    delays = gif_delays(p("a.gif"))
    expect(not r.stderr and delays[:21] == [4] * 21 and delays[21:] == [150],
           f"GIF 25 fps with a 1.5 s hold: delays {delays}, stderr {r.stderr!r}")
    r = run("animate", *ROAD, "--fps", 60, "-o", p("b.gif"))
    err = r.stderr.decode()
    expect(err.startswith("jamscope: animate: ") and "50 frames a second" in err and
           err.count("\n") == 1, f"GIF at 60 fps: {err!r}")
    expect(gif_delays(p("b.gif")) == [2] * 21, "GIF at 60 fps: 2/100 s each")

    # Rates whose delay is not a whole 1/100 s: the nearest one (halves up),
    # not the truncated one, and the rate it makes named; a hold rounded
    # to the nearest 1/100 s.  Expected from 100 / fps by hand.
    for fps, cs, hold, hold_cs in ((15, 7, 0.337, 34), (13, 8, 0.0149, 1), (40, 3, 1.006, 101),
                                   (30, 3, 0.5, 50), (7, 14, 2.004, 200), (11, 9, 0.125, 13)):
        out = p(f"r{fps}.gif")
        r = run("animate", *ROAD, "--fps", fps, "--hold", hold, "-o", out)
        delays = gif_delays(out)
        err = r.stderr.decode()
        expect(delays[:21] == [cs] * 21 and delays[21:] == [hold_cs],
               f"GIF at {fps} fps, hold {hold}: delays {delays[:3]}..{delays[-2:]}, expected "
               f"{cs}/100 s a frame and {hold_cs}/100 s more")
        expect(f"--fps {fps} is written as {100 / cs:g} frames a second ({cs}/100 s each"
               in err, f"GIF at {fps} fps names the rate it writes: {err!r}")

    # Refused: a hold on PNG frames, a name of another format.
    r = run("animate", *ROAD, "--hold", 1, "-o", p("frames/%03d.png"), code=2)
    r = run("animate", *ROAD, "--hold", -1, "-o", p("c.mp4"), code=2)
    r = run("animate", *ROAD, "-o", p("c.mkv"), code=2)
    expect(not os.path.exists(p("c.mp4")) and not os.path.exists(p("c.mkv")),
           "a refused video was written")

for pr in problems:
    print(pr)
print(f"{len(problems)} problems")
sys.exit(1 if problems else 0)
