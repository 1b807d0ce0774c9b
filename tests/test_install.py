#!/usr/bin/env python3
"""`meson install` as a packager runs it: into a scratch DESTDIR, the tree
holds bin/jamscope, both libraries shared (with a versioned soname) and
static (a real archive, not a thin one), the headers under
include/jamscope/, jamscope.pc and jamscope-render.pc, the man page and
bash's completion.  A C program built with `pkg-config --cflags --libs
jamscope` only reproduces Fig. 1D-ex-fig (a) through the jam_sim calls,
byte for byte against the golden file; a C++ one links the render library;
the shared libraries export jam_ symbols only.
test_install.py BUILD_DIR SOURCE_DIR"""
import glob
import os
import shutil
import subprocess
import sys
import tempfile

build, source = sys.argv[1], sys.argv[2]
# A sanitized build's libraries need the sanitizers' runtimes in the program.
sanitize = [f"-fsanitize={sys.argv[3]}"] if len(sys.argv) > 3 and sys.argv[3] != "none" else []
failures = []


def expect(cond, what):
    if not cond:
        failures.append(what)


def run(cmd, env=None, **kw):
    p = subprocess.run(cmd, capture_output=True, text=True, env=env, **kw)
    expect(p.returncode == 0, f"{' '.join(cmd)}: exit {p.returncode}: {p.stderr.strip()}")
    return p


with tempfile.TemporaryDirectory() as dest:
    run(["meson", "install", "-C", build, "--destdir", dest, "--no-rebuild", "--quiet"])
    files = {os.path.relpath(p, dest) for p in glob.glob(dest + "/**", recursive=True)}
    pcs = [f for f in files if f.endswith("/pkgconfig/jamscope.pc")]
    expect(len(pcs) == 1, f"no jamscope.pc among {sorted(files)}")
    if not pcs:
        print("\n".join(failures))
        sys.exit(1)
    pcdir = os.path.dirname(os.path.join(dest, pcs[0]))
    libdir = os.path.dirname(pcdir)
    prefix = os.path.dirname(os.path.dirname(os.path.join(dest, [f for f in files if f.endswith("bin/jamscope")][0])))
    for name in ("bin/jamscope", "include/jamscope/jamscope.h",
                 "include/jamscope/jamscope_claims.h", "include/jamscope/jamscope_version.h",
                 "include/jamscope/jamscope_render.h", "share/man/man1/jamscope.1",
                 "share/bash-completion/completions/jamscope"):
        expect(os.path.isfile(os.path.join(prefix, name)), f"not installed: {name}")
    for lib in ("libjamscope", "libjamscope-render"):
        expect(os.path.isfile(f"{pcdir}/{lib.replace('lib', '', 1)}.pc"), f"no {lib} .pc file")
        expect(os.path.islink(f"{libdir}/{lib}.so"), f"no {lib}.so link")
        soname = run(["objdump", "-p", f"{libdir}/{lib}.so"]).stdout
        expect(f"SONAME               {lib}.so.0" in soname, f"{lib}: no versioned soname")
        with open(f"{libdir}/{lib}.a", "rb") as f:
            expect(f.read(8) == b"!<arch>\n", f"{lib}.a is not a plain archive")
        # A copied archive still works: ar lists its members.
        copy = f"{dest}/copied.a"
        shutil.copy(f"{libdir}/{lib}.a", copy)
        members = run(["ar", "t", copy]).stdout.split()
        expect(len(members) > 3, f"{lib}.a copied: no members")
        syms = run(["nm", "-D", "--defined-only", f"{libdir}/{lib}.so"]).stdout.split("\n")
        names = [s.split()[-1] for s in syms if s.strip()]
        bad = [n for n in names if not n.startswith("jam_") and n != "JAMSCOPE_0"]
        expect(names and not bad, f"{lib}.so exports {bad[:10]}")
    # Every function the installed headers declare is in the libraries
    # (absent backends included: they answer JAM_ENOTSUP), so a program
    # never meets a missing symbol.
    import re
    exported = set()
    for lib in ("libjamscope", "libjamscope-render"):
        out = run(["nm", "-D", "--defined-only", f"{libdir}/{lib}.so"]).stdout
        exported |= {l.split()[-1].split("@")[0] for l in out.splitlines() if l.strip()}
    all_declared = set()
    for header in ("jamscope.h", "jamscope_claims.h", "jamscope_render.h"):
        text = open(os.path.join(prefix, "include/jamscope", header)).read()
        text = re.sub(r"/\*.*?\*/", "", text, flags=re.S)
        declared = set(re.findall(r"(?<!enum )(?<!struct )\b(jam_[a-z0-9_]+)\s*\(", text))
        all_declared |= declared
        missing = sorted(declared - exported)
        expect(declared and not missing, f"{header} declares what no library defines: {missing}")
    # ... and the libraries export nothing else (no private jam_share_*).
    undeclared = sorted(exported - all_declared - {"JAMSCOPE_0"})
    expect(not undeclared, f"exported but declared in no installed header: {undeclared}")
    # bash completion: valid bash that completes jamscope's commands.
    if shutil.which("bash"):
        comp = os.path.join(prefix, "share/bash-completion/completions/jamscope")
        p = run(["bash", "-c", f'source "{comp}" && COMP_WORDS=(jamscope di) COMP_CWORD=1 && '
                 '_jamscope && echo "${COMPREPLY[@]}"'])
        expect(p.stdout.split() == ["diagram"], f"completion of 'jamscope di': {p.stdout!r}")
        p = run(["bash", "-c", f'source "{comp}" && COMP_WORDS=({prefix}/bin/jamscope diagram --wor) '
                 'COMP_CWORD=2 && _jamscope && echo "${COMPREPLY[@]}"'])
        expect(p.stdout.split() == ["--worldlines"], f"completion of diagram --wor: {p.stdout!r}")
        # The models as the library's table names them (from jamscope itself).
        p = run(["bash", "-c", f'source "{comp}" && COMP_WORDS=({prefix}/bin/jamscope print --model "") '
                 'COMP_CWORD=3 && _jamscope && echo "${COMPREPLY[@]}"'])
        expect(p.stdout.split() == ["slow", "speedy", "road2d", "nasch"],
               f"completion of print --model: {p.stdout!r}")
        p = run(["bash", "-c", f'source "{comp}" && COMP_WORDS=({prefix}/bin/jamscope print --lattice "") '
                 'COMP_CWORD=3 && _jamscope && echo "${COMPREPLY[@]}"'])
        expect(p.stdout.split() == ["ring", "line", "open"],
               f"completion of print --lattice: {p.stdout!r}")
    man = run(["man", "-l", "-P", "cat", os.path.join(prefix, "share/man/man1/jamscope.1")],
              env=dict(os.environ, MANWIDTH="100")) if shutil.which("man") else None
    if man:
        for cmd in ("print", "stats", "diagram", "animate", "sweep", "plot", "check", "gallery"):
            expect(f"jamscope {cmd}" in man.stdout, f"the man page has no section for {cmd}")

    env = dict(os.environ, PKG_CONFIG_PATH=pcdir, PKG_CONFIG_SYSROOT_DIR=dest)
    env.pop("PKG_CONFIG_LIBDIR", None)
    flags = run(["pkg-config", "--cflags", "--libs", "jamscope"], env=env).stdout.split()
    exe = f"{dest}/fig1d"
    run(["cc", "-std=c11", "-Wall", "-Werror", f"{source}/tests/install/fig1d.c", "-o", exe]
        + sanitize + flags)
    out = run([exe], env=dict(os.environ, LD_LIBRARY_PATH=libdir)).stdout
    golden = open(f"{source}/tests/golden/fig-1d-ex-a.txt").read()
    expect(out == golden, f"Fig. 1D-ex-fig (a) through jam_sim:\n{out}\nexpected\n{golden}")
    expect("libjamscope.so.0" in run(["ldd", exe], env=dict(os.environ, LD_LIBRARY_PATH=libdir)).stdout,
           "fig1d is not linked with the shared library")
    # The claims and a sweep's points, and the version macros.
    exe = f"{dest}/claims"
    run(["cc", "-std=c11", "-Wall", "-Werror", f"{source}/tests/install/claims.c", "-o", exe]
        + sanitize + flags)
    out = run([exe], env=dict(os.environ, LD_LIBRARY_PATH=libdir)).stdout.splitlines()
    table = run([f"{build}/jamscope", "check", "--max-n", "6", "--no-random"]).stdout
    rows = table.split("\n\n")[0].splitlines()[1:]
    want = [f"{r[:53].rstrip()}: {r[110:].split(' (')[0]}" for r in rows]
    expect(out[:len(want)] == want, f"the claims through the library: {out[:3]}... against "
           f"check's {want[:3]}...")
    from fractions import Fraction
    for line, d in zip(out[len(want):], range(1, 10)):
        rho = Fraction(d, 10)
        v = min(Fraction(1), 1 / rho - 1)
        expect(line == f"rho={d / 10:.1f} m={10 * d} velocity={v.numerator}/{v.denominator}",
               f"a sweep's point through the library: {line}, Theorem 1D-th says {v}")
    # A sweep in shards, written and merged through the sweep table: the
    # CLI's CSV byte for byte.
    render_flags = run(["pkg-config", "--cflags", "--libs", "jamscope-render"], env=env).stdout.split()
    exe = f"{dest}/sweep_table"
    run(["cc", "-std=c11", "-Wall", "-Werror", f"{source}/tests/install/sweep_table.c", "-o", exe]
        + sanitize + render_flags)
    os.makedirs(f"{dest}/shards", exist_ok=True)
    out = run([exe, f"{dest}/shards"], env=dict(os.environ, LD_LIBRARY_PATH=libdir)).stdout
    cli = run([f"{build}/jamscope", "sweep", "-N", "60", "--densities", "0.1:0.9:0.1",
               "--seeds", "2", "-o", "-"]).stdout
    expect(out == cli and out.count("\n") == 19,
           f"the merged shards through the library:\n{out[:300]}\nthe CLI's sweep:\n{cli[:300]}")
    shard = open(f"{dest}/shards/part2.csv").read().splitlines()
    expect(shard[0].startswith("# jamscope sweep shard 2/3: model=slow dual=0 N=60 ")
           and len(shard) == 2 + 6, f"shard 2/3 through the library: {shard[:3]}")
    if shutil.which("c++"):
        flags = render_flags
        cxx = f"{dest}/render"
        run(["c++", "-Wall", "-Werror", f"{source}/tests/install/render.cpp", "-o", cxx]
            + sanitize + flags)
        out = run([cxx], env=dict(os.environ, LD_LIBRARY_PATH=libdir)).stdout
        expect(out.split() == [run([f"{prefix}/bin/jamscope", "--version"]).stdout.split()[1],
                               "paper"], f"the C++ program printed {out!r}")

for f in failures:
    print("FAIL:", f)
print(f"{len(failures)} failures")
sys.exit(1 if failures else 0)
