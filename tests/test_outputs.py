#!/usr/bin/env python3
"""Outputs never harm what is on disk, each case as a user hits it: a
symbolic link is written through and stays (to a file, dangling, a chain,
/dev/stdout and a link to /proc/self/fd/1 with stdout a file, a pipe, or
appended to); a FIFO read by another process, /dev/null and /dev/full are
written directly and stay devices; a folder is exit 2; a read-only folder
and a file-size limit (ulimit -f) fail with exit 1 and leave the old file;
new files get 0666 & ~umask, existing ones keep their mode; the name's
extension picks the format and a name claiming one the command cannot write
is exit 2; -o - works for every single-stream output; 32 processes writing
one file leave one complete output.  After every case the scratch folder
is compared with a snapshot taken before it: only the expected entries
changed."""
import os
import resource
import shutil
import stat
import struct
import subprocess
import sys
import tempfile
import threading
import zlib

jamscope = os.path.abspath(sys.argv[1])
failures = []
LIT = "0011011100010"


def expect(cond, what):
    if not cond:
        failures.append(what)


def run(*args, code=0, stdout=None, preexec=None, binary=None):
    p = subprocess.run([binary or jamscope, *args], stdout=stdout or subprocess.PIPE,
                       stderr=subprocess.PIPE, preexec_fn=preexec)
    if p.returncode != code:
        failures.append(f"{args}: exit {p.returncode}, expected {code}: "
                        f"{p.stderr.decode(errors='replace').strip()}")
    err = p.stderr.decode(errors="replace")
    if code != 0:
        expect(err.startswith("jamscope: ") and err.count("\n") == 1,
               f"{args}: not one 'jamscope: what: why' line: {err!r}")
    return p


def snapshot(root):
    """Every entry under root: its type, mode, size, inode, mtime, link."""
    snap = {}
    for dirpath, dirs, files in os.walk(root):
        for name in dirs + files:
            p = os.path.join(dirpath, name)
            st = os.lstat(p)
            link = os.readlink(p) if stat.S_ISLNK(st.st_mode) else None
            snap[os.path.relpath(p, root)] = (stat.S_IFMT(st.st_mode), stat.S_IMODE(st.st_mode),
                                              st.st_size, st.st_ino, st.st_mtime_ns, link)
    return snap


def unchanged_but(root, before, changed, what):
    """The folder as before, but for the names in `changed`."""
    after = snapshot(root)
    for name in set(before) | set(after):
        if name in changed:
            continue
        if before.get(name) != after.get(name):
            failures.append(f"{what}: {name} changed: {before.get(name)} -> {after.get(name)}")


def png_ok(data):
    """A complete PNG: signature, IHDR first, every chunk's CRC, IEND last."""
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        return False
    pos, kinds = 8, []
    while pos + 12 <= len(data):
        n, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + n]
        if len(body) != n:
            return False
        crc, = struct.unpack(">I", data[pos + 8 + n:pos + 12 + n])
        if zlib.crc32(kind + body) != crc:
            return False
        kinds.append(kind)
        pos += 12 + n
    return pos == len(data) and kinds[:1] == [b"IHDR"] and kinds[-1:] == [b"IEND"]


def pdf_ok(data):
    return data.startswith(b"%PDF-") and data.rstrip().endswith(b"%%EOF")


def gif_ok(data):
    return data[:6] == b"GIF89a" and data[-1:] == b";"


def svg_ok(data):
    return b"<svg" in data[:400] and data.rstrip().endswith(b"</svg>")


FIG = ["diagram", "--init", LIT, "--steps", "7"]
PRINTED = subprocess.run([jamscope, "print", "--init", LIT, "--steps", "7"],
                         capture_output=True, check=True).stdout


def symlinks(d):
    # A link to a file in another folder: the target is written, the link stays.
    os.mkdir(f"{d}/data")
    with open(f"{d}/data/target.png", "wb") as f:
        f.write(b"old")
    os.symlink("data/target.png", f"{d}/link.png")
    before = snapshot(d)
    run(*FIG, "-o", f"{d}/link.png")
    expect(os.path.islink(f"{d}/link.png") and os.readlink(f"{d}/link.png") == "data/target.png",
           "the link was replaced")
    expect(png_ok(open(f"{d}/data/target.png", "rb").read()), "the link's target is no PNG")
    unchanged_but(d, before, {"data/target.png", "data"}, "symlink to a file")

    # A dangling link: its target is made.
    os.symlink("made.txt", f"{d}/dangling.txt")
    before = snapshot(d)
    run("print", "--init", LIT, "--steps", "7", "-o", f"{d}/dangling.txt")
    expect(os.path.islink(f"{d}/dangling.txt"), "the dangling link was replaced")
    expect(open(f"{d}/made.txt", "rb").read() == PRINTED, "the dangling link's target is wrong")
    unchanged_but(d, before, {"made.txt"}, "dangling symlink")

    # A chain of two links, the last one relative to its own folder.
    os.mkdir(f"{d}/sub")
    os.symlink("../data/end.txt", f"{d}/sub/hop")
    os.symlink("sub/hop", f"{d}/first.txt")
    before = snapshot(d)
    run("print", "--init", LIT, "--steps", "7", "-o", f"{d}/first.txt")
    expect(open(f"{d}/data/end.txt", "rb").read() == PRINTED, "a chain of links: wrong target")
    unchanged_but(d, before, {"data/end.txt", "data"}, "a chain of links")

    # A link loop is an error, and nothing is made.
    os.symlink("loop-b", f"{d}/loop-a")
    os.symlink("loop-a", f"{d}/loop-b")
    before = snapshot(d)
    run("print", "--init", LIT, "-o", f"{d}/loop-a", code=1)
    unchanged_but(d, before, set(), "a link loop")


def fd_links(d):
    # /dev/stdout with stdout redirected to a file (the case), and a
    # link of ours to /proc/self/fd/1: the redirected file gets the bytes;
    # the links stay.
    dev_stdout = os.lstat("/dev/stdout")
    piped = run(*FIG, "-o", "/dev/stdout").stdout
    expect(png_ok(piped), "-o /dev/stdout into a pipe: no PNG")
    before = snapshot(d)
    with open(f"{d}/d.png", "wb") as f:
        run(*FIG, "-o", "/dev/stdout", stdout=f)
    expect(open(f"{d}/d.png", "rb").read() == piped, "-o /dev/stdout > d.png: wrong bytes")
    after = os.lstat("/dev/stdout")
    expect((after.st_mode, after.st_ino) == (dev_stdout.st_mode, dev_stdout.st_ino)
           and os.readlink("/dev/stdout") == "/proc/self/fd/1", "/dev/stdout was replaced")
    unchanged_but(d, before, {"d.png"}, "-o /dev/stdout > d.png")

    os.symlink("/proc/self/fd/1", f"{d}/out.txt")
    before = snapshot(d)
    with open(f"{d}/captured.txt", "wb") as f:
        run("print", "--init", LIT, "--steps", "7", "-o", f"{d}/out.txt", stdout=f)
    expect(open(f"{d}/captured.txt", "rb").read() == PRINTED,
           "a link to /proc/self/fd/1: stdout did not get the lines")
    expect(os.readlink(f"{d}/out.txt") == "/proc/self/fd/1", "the link to fd 1 was replaced")
    unchanged_but(d, before, {"captured.txt"}, "a link to /proc/self/fd/1")

    # Appending (>>) keeps what the file had.
    with open(f"{d}/log.txt", "wb") as f:
        f.write(b"before\n")
    with open(f"{d}/log.txt", "ab") as f:
        run("print", "--init", LIT, "--steps", "7", "-o", "/dev/stdout", stdout=f)
    expect(open(f"{d}/log.txt", "rb").read() == b"before\n" + PRINTED,
           "-o /dev/stdout >> log: the earlier lines were lost")


def devices(d):
    # A FIFO read by another process: streamed into, stays a FIFO.
    os.mkfifo(f"{d}/pipe.png")
    got = []
    reader = threading.Thread(target=lambda: got.append(open(f"{d}/pipe.png", "rb").read()))
    reader.start()
    before = snapshot(d)
    run(*FIG, "-o", f"{d}/pipe.png")
    reader.join(30)
    expect(got and png_ok(got[0]), "the FIFO's reader got no complete PNG")
    expect(stat.S_ISFIFO(os.lstat(f"{d}/pipe.png").st_mode), "the FIFO was replaced")
    unchanged_but(d, before, {"pipe.png"}, "a FIFO")  # its mtime moves

    run(*FIG, "-o", "/dev/null")
    expect(stat.S_ISCHR(os.stat("/dev/null").st_mode), "/dev/null is no longer a device")
    p = run("stats", "--init", "random:rho=0.5", "-N", "5000", "--steps", "100", "-o",
            "/dev/full", code=1)
    expect(b"No space left on device" in p.stderr, "/dev/full: the reason is not given")
    expect(stat.S_ISCHR(os.stat("/dev/full").st_mode), "/dev/full is no longer a device")

    # A folder is bad input, and is left alone.
    os.mkdir(f"{d}/folder.png")
    before = snapshot(d)
    run(*FIG, "-o", f"{d}/folder.png", code=2)
    unchanged_but(d, before, set(), "a folder")


def read_only(d):
    """A folder the user cannot write to; as root, the run is made as
    nobody (root writes anywhere)."""
    os.chmod(d, 0o755)
    ro = f"{d}/ro"
    os.mkdir(ro)
    with open(f"{ro}/keep.png", "wb") as f:
        f.write(b"old")
    os.chmod(f"{ro}/keep.png", 0o644)
    binary, preexec = jamscope, None
    if os.geteuid() == 0:
        if not shutil.which("setpriv"):
            print("read-only folder: skipped (root without setpriv)")
            return
        # A copy any user can run, in a folder any user can reach.
        binary = f"{d}/jamscope"
        shutil.copy(jamscope, binary)
        os.chmod(binary, 0o755)
        os.chmod(ro, 0o755)

        def preexec():
            os.setgroups([])
            os.setgid(65534)
            os.setuid(65534)
    else:
        os.chmod(ro, 0o555)
    before = snapshot(d)
    p = run(*FIG, "-o", f"{ro}/keep.png", code=1, preexec=preexec, binary=binary)
    expect(b"Permission denied" in p.stderr, f"read-only folder: {p.stderr!r}")
    run(*FIG, "-o", f"{ro}/new.png", code=1, preexec=preexec, binary=binary)
    unchanged_but(d, before, set(), "a read-only folder")
    expect(open(f"{ro}/keep.png", "rb").read() == b"old", "the read-only folder's file changed")
    os.chmod(ro, 0o755)


def size_limit(d):
    with open(f"{d}/big.png", "wb") as f:
        f.write(b"old")
    before = snapshot(d)

    def limit():
        resource.setrlimit(resource.RLIMIT_FSIZE, (8192, 8192))  # ulimit -f 8
    p = run("diagram", "--init", "random:rho=0.5", "-N", "2000", "--steps", "2000", "-o",
            f"{d}/big.png", code=1, preexec=limit)
    expect(b"File too large" in p.stderr, f"ulimit -f: the reason is not given: {p.stderr!r}")
    expect(open(f"{d}/big.png", "rb").read() == b"old", "ulimit -f: the old file was lost")
    unchanged_but(d, before, set(), "a file-size limit")


def modes(d):
    def mask():
        os.umask(0o027)
    run("print", "--init", LIT, "-o", f"{d}/new.txt", preexec=mask)
    expect(stat.S_IMODE(os.stat(f"{d}/new.txt").st_mode) == 0o640,
           f"a new file under umask 027: mode {oct(os.stat(f'{d}/new.txt').st_mode)}")
    for mode in (0o600, 0o755, 0o444):
        p = f"{d}/kept-{mode:o}.txt"
        with open(p, "wb") as f:
            f.write(b"x")
        os.chmod(p, mode)
        if mode == 0o444 and os.geteuid() != 0:
            continue  # a read-only file in a writable folder is replaced by root only
        run("print", "--init", LIT, "-o", p)
        expect(stat.S_IMODE(os.stat(p).st_mode) == mode, f"an existing {mode:o} file lost its mode")
        expect(open(p, "rb").read() == PRINTED.split(b"\n")[0] + b"\n", "wrong content")


def formats(d):
    before = snapshot(d)
    for name in ("a.pdf", "a.svg", "a.jpg", "a.tiff", "a.gif", "a.csv", "A.JPEG"):
        p = run(*FIG, "-o", f"{d}/{name}", code=2)
        expect(b".png" in p.stderr, f"{name}: the formats diagram writes are not named")
    run(*FIG, "--axes", "-o", f"{d}/a.jpg", code=2)
    run(*FIG, "--axes", "--format", "png", "-o", f"{d}/a.pdf", code=2)
    run(*FIG, "--format", "gif", "-o", "-", code=2)
    run(*FIG, "--format", "nope", "-o", "-", code=2)
    run("print", "--init", LIT, "-o", f"{d}/p.csv", code=2)
    run("stats", "--init", LIT, "-o", f"{d}/s.txt", code=2)
    run("sweep", "-N", "20", "--densities", "0.2:0.8:0.3", "-o", f"{d}/s.json", code=2)
    run("plot", "fundamental", "-N", "20", "-o", f"{d}/p.gif", code=2)
    run("animate", "--init", LIT, "-o", f"{d}/a.png", code=2)  # PNG frames need a pattern
    run("animate", "--init", LIT, "-o", f"{d}/a.mkv", code=2)
    run("diagram", "--init", LIT, "-o", f"{d}/d.mp4", code=2)  # a video is an animation's
    unchanged_but(d, before, set(), "refused formats")

    # The extension decides, --format for names that say none.
    run("stats", "--init", LIT, "--steps", "3", "-o", f"{d}/s.json")
    expect(open(f"{d}/s.json", "rb").read().lstrip().startswith(b"{"), "stats .json: no JSON")
    run("stats", "--init", LIT, "--steps", "3", "-o", f"{d}/s.CSV")
    expect(open(f"{d}/s.CSV", "rb").read().startswith(b"t,"), "stats .CSV: no CSV")
    run("stats", "--init", LIT, "--steps", "3", "--format", "json", "-o", f"{d}/s.dat")
    expect(open(f"{d}/s.dat", "rb").read().lstrip().startswith(b"{"), "--format json: no JSON")
    run(*FIG, "--axes", "-o", f"{d}/fig")
    expect(png_ok(open(f"{d}/fig", "rb").read()), "a figure without extension: no PNG")


def to_stdout():
    checks = [
        (FIG + ["-o", "-"], png_ok),
        (FIG + ["--axes", "--format", "pdf", "-o", "-"], pdf_ok),
        (FIG + ["--axes", "--format", "svg", "-o", "-"], svg_ok),
        (FIG + ["--axes", "-o", "-"], png_ok),
        (["animate", "--init", LIT, "--steps", "1", "--size", "96x64", "--substeps", "1",
          "-o", "-"], gif_ok),
        (["plot", "fundamental", "-N", "20", "--seeds", "1", "-o", "-"], png_ok),
        (["plot", "fundamental", "-N", "20", "--seeds", "1", "--format", "pdf", "-o", "-"],
         pdf_ok),
        (["sweep", "-N", "20", "--densities", "0.2:0.8:0.3", "-o", "-"],
         lambda b: b.startswith(b"rho,seed,velocity")),
        (["sweep", "-N", "20", "--densities", "0.2:0.8:0.3", "--format", "svg", "-o", "-"],
         svg_ok),
        (["stats", "--init", LIT, "--format", "json", "-o", "-"], lambda b: b.startswith(b"{")),
        (["print", "--init", LIT, "--steps", "7", "-o", "-"], lambda b: b == PRINTED),
    ]
    built = run("--version").stdout.decode()
    for args, ok in checks:
        if args[0] == "animate" and "OSMesa)   yes" not in built:
            print("animate -o -: skipped (built without OSMesa)")
            continue
        if "--axes" in args or args[0] in ("plot",) or "svg" in args:
            if "(cairo)       yes" not in built:
                print(f"{args[0]}: skipped (built without cairo)")
                continue
        p = run(*args)
        expect(ok(p.stdout), f"{args}: -o - gave no complete output")


def concurrent(d):
    """32 writers of one file, each a different complete output: the file
    left is exactly one of them, and no temporary file is."""
    n = 32
    inits = [f"random:rho=0.5,seed={i + 1}" for i in range(n)]
    expected = set()
    for init in inits:
        expected.add(subprocess.run([jamscope, "print", "--init", init, "-N", "600", "--steps",
                                     "600"], capture_output=True, check=True).stdout)
    for rounds in range(3):
        procs = [subprocess.Popen([jamscope, "print", "--init", init, "-N", "600", "--steps",
                                   "600", "-o", f"{d}/same.txt"], stderr=subprocess.PIPE)
                 for init in inits]
        for p in procs:
            p.wait()
            expect(p.returncode == 0, f"a concurrent writer failed: {p.stderr.read()!r}")
            p.stderr.close()
        expect(open(f"{d}/same.txt", "rb").read() in expected,
               "32 writers: the file is not one complete output")
        expect(os.listdir(d) == ["same.txt"], f"32 writers left {sorted(os.listdir(d))}")
    # And as PNGs, each complete.
    procs = [subprocess.Popen([jamscope, "diagram", "--init", init, "-N", "400", "--steps",
                               "400", "-o", f"{d}/same.png"]) for init in inits]
    for p in procs:
        expect(p.wait() == 0, "a concurrent PNG writer failed")
    expect(png_ok(open(f"{d}/same.png", "rb").read()), "32 PNG writers: not one complete PNG")


def help_and_version():
    for cmd in ("print", "stats", "diagram", "animate", "sweep", "plot", "check", "gallery"):
        a = run("help", cmd).stdout
        b = run(cmd, "--help").stdout
        expect(a == b and a.startswith(b"usage: jamscope " + cmd.encode()),
               f"help {cmd} differs from {cmd} --help")
    run("help", "nope", code=2)
    v = run("--version").stdout.decode()
    for part in ("libpng", "cairo", "OSMesa", "EGL", "giflib", "MPI", "AVX2"):
        expect(part in v, f"--version does not say whether it has {part}")


def main():
    for case in (symlinks, fd_links, devices, read_only, size_limit, modes, formats,
                 concurrent):
        with tempfile.TemporaryDirectory() as d:
            try:
                case(d)
            except OSError as e:
                failures.append(f"{case.__name__}: {e}")
            os.chmod(d, 0o700)
    to_stdout()
    help_and_version()
    for f in failures:
        print("FAIL:", f)
    print(f"{len(failures)} failures")
    sys.exit(1 if failures else 0)


main()
