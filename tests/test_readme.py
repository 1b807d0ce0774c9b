"""The README tells the truth about the repository: every file it names is
there, the licence the build declares is in LICENSE, and every JSON output
it shows is what the command it shows prints today.

    test_readme.py SOURCE_ROOT JAMSCOPE
"""

import json
import os
import re
import shlex
import subprocess
import sys

root, jam = sys.argv[1], sys.argv[2]
failures = []
readmes = ["README.md", "gallery/README.md"]
TOP = "src|tests|gallery|tools|bench|doc|examples|python|include|render|shaders"
path_re = re.compile(r"(?<![\w./-])((?:%s)/[\w./%%-]*[\w])" % TOP)
link_re = re.compile(r"\]\(([^)#:]+)\)")

for name in readmes:
    text = open(os.path.join(root, name)).read()
    base = os.path.dirname(name)
    named = set()
    for m in path_re.finditer(text):
        p = m.group(1)
        if "%" in p or "NAME" in p or p.startswith("tests/golden/") and "*" in p:
            continue
        named.add(p)
    for m in link_re.finditer(text):
        named.add(os.path.normpath(os.path.join(base, m.group(1))))
    for word in ("LICENSE", "pyproject.toml", "meson_options.txt"):
        if re.search(r"`%s`" % re.escape(word), text):
            named.add(word)
    for p in sorted(named):
        # A path written from the README's own folder, or from the top.
        # (a build target is named by its source: tests/fuzz/fuzz_x for fuzz_x.c)
        if not any(os.path.exists(os.path.join(root, d, p) + ext)
                   for d in ("", base) for ext in ("", ".c")):
            failures.append(f"{name} names {p}, which is not in the repository")

# The licence: meson.build's, in LICENSE.
meson = open(os.path.join(root, "meson.build")).read()
declared = re.search(r"license\s*:\s*'([^']+)'", meson).group(1)
lic = os.path.join(root, "LICENSE")
if not os.path.exists(lic) or declared not in open(lic).read().split("\n")[0]:
    failures.append(f"LICENSE does not hold the {declared} licence meson.build declares")

# JSON blocks: each after a ```sh block whose command made it.
text = open(os.path.join(root, "README.md")).read()
blocks = re.findall(r"```(\w*)\n(.*?)```", text, re.S)
shown = 0
for i, (lang, body) in enumerate(blocks):
    if lang != "json":
        continue
    prev = blocks[i - 1][1].strip() if i else ""
    if not prev.startswith("$ jamscope "):
        failures.append("a JSON block without its command before it")
        continue
    args = shlex.split(prev[len("$ jamscope "):])
    p = subprocess.run([jam, *args], capture_output=True, text=True, timeout=60)
    if p.returncode != 0:
        failures.append(f"{prev}: exit {p.returncode}: {p.stderr.strip()}")
        continue
    if json.loads(body) != json.loads(p.stdout):
        failures.append(f"{prev}: the README's JSON is not what it prints")
    shown += 1
if shown == 0:
    failures.append("no JSON output shown in the README")

for f in failures:
    print("FAIL:", f)
print(f"{len(failures)} problems; {shown} JSON outputs compared")
sys.exit(1 if failures else 0)
