"""`pip install --no-build-isolation .` as the README says it, into a fresh
virtual environment (with Debian's numpy, meson-python and pytest seen
through --system-site-packages), then the Python suite against what it
installed, not the build tree."""

import os
import subprocess
import sys
import tempfile

src, cli = sys.argv[1], sys.argv[2]
with tempfile.TemporaryDirectory() as tmp:
    venv = os.path.join(tmp, "venv")
    subprocess.run([sys.executable, "-m", "venv", "--system-site-packages", venv], check=True)
    py = os.path.join(venv, "bin", "python")
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "MESON_BUILD_ROOT")}
    p = subprocess.run([py, "-m", "pip", "install", "--no-build-isolation", "--no-index",
                        "--quiet", src], env=env, capture_output=True, text=True)
    if p.returncode != 0:
        sys.exit(f"pip install failed ({p.returncode}):\n{p.stdout}\n{p.stderr}")
    where = subprocess.run([py, "-c", "import jamscope; print(jamscope.__file__)"], env=env,
                           cwd=tmp, capture_output=True, text=True, check=True).stdout.strip()
    if not where.startswith(venv):
        sys.exit(f"jamscope imported from {where}, not the virtual environment")
    listing = subprocess.run([py, "-m", "pip", "show", "-f", "jamscope"], env=env,
                             capture_output=True, text=True, check=True).stdout
    # The package alone: no CLI, headers or libraries in the wheel.
    for stray in ("bin/jamscope", "include/", "libjamscope"):
        if stray in listing:
            sys.exit(f"the wheel installed {stray}:\n{listing}")
    # --target, as a user without a venv would (numpy from Debian, not pip).
    target = os.path.join(tmp, "target")
    p = subprocess.run([sys.executable, "-m", "pip", "install", "--no-build-isolation",
                        "--no-index", "--quiet", "--target", target, src], env=env,
                       capture_output=True, text=True)
    if p.returncode != 0:
        sys.exit(f"pip install --target failed ({p.returncode}):\n{p.stdout}\n{p.stderr}")
    check = subprocess.run([sys.executable, "-c", "import jamscope; "
                            "print(jamscope.__file__, jamscope.Sim(init='0101').diagram(1).sum())"],
                           env={**env, "PYTHONPATH": target}, cwd=tmp, capture_output=True,
                           text=True)
    if check.returncode != 0 or not check.stdout.startswith(target) or \
            not check.stdout.strip().endswith(" 4"):
        sys.exit(f"the --target install does not import: {check.stdout} {check.stderr}")
    env["JAMSCOPE_CLI"] = cli
    env["PYTHONDONTWRITEBYTECODE"] = "1"
    p = subprocess.run([py, "-m", "pytest", "-q", "-p", "no:cacheprovider",
                        os.path.join(src, "python", "tests")], env=env, cwd=tmp)
    sys.exit(p.returncode)
