#!/usr/bin/env python3
"""The report and the gallery as web pages, in a real browser.

Renders the gallery (which writes report.pdf, report.html and index.html
beside its pictures), then drives Debian's Chromium headless through
chromedriver: both pages from disk, at 375 and 1280 px, in the light and
the dark theme.  On each: no console errors; every image loads and every
video's first frame decodes; no element reaches past the viewport; the
screenshot is not blank, and the two themes' differ.  In the report,
every claim heading has its own anchor, each scrolls its heading into
view, and every label of the paper a claim cites (Theorem 1D-th, Prop.
var-pr-unb; the paper's \\label{}s, pinned in paper-labels.txt) is an anchor; the page's
text holds every claim and every verdict sentence the PDF holds
(pdftotext against the DOM).  Both pages validate (tidy -errors), the
same command gives the same bytes, and report.html is under 2 MB.

    test_web.py JAMSCOPE GALLERY_README PAPER_LABELS VERDICTS

Exits 77 (skipped) with a message where selenium, chromedriver or
Chromium are missing.
"""
import io
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time

problems = []


def check(ok, what):
    if not ok:
        problems.append(what)
        print("FAIL:", what)


def browser(home):
    """Chromium headless through chromedriver, with a profile of its own in
    `home` (CI's HOME may be unset or read-only) and no proxy between the
    test and chromedriver (both on loopback); tried twice, since a browser
    that fails to start on a loaded machine usually starts the next time."""
    from selenium import webdriver
    from selenium.webdriver.chrome.options import Options
    from selenium.webdriver.chrome.service import Service
    for var in ("http_proxy", "https_proxy", "HTTP_PROXY", "HTTPS_PROXY", "all_proxy",
                "ALL_PROXY"):
        os.environ.pop(var, None)
    os.environ["HOME"] = home
    os.environ.setdefault("XDG_RUNTIME_DIR", home)
    for attempt in (1, 2):
        o = Options()
        for a in ("--headless=new", "--no-sandbox", "--disable-gpu", "--hide-scrollbars",
                  "--disable-dev-shm-usage", "--window-size=1280,900", "--no-first-run",
                  "--no-proxy-server", f"--user-data-dir={home}/profile{attempt}"):
            o.add_argument(a)
        o.binary_location = shutil.which("chromium") or shutil.which("chromium-browser")
        o.set_capability("goog:loggingPrefs", {"browser": "ALL"})
        try:
            return webdriver.Chrome(service=Service(shutil.which("chromedriver")), options=o)
        except Exception as e:  # selenium's own kinds, and OSError
            print(f"the browser did not start (attempt {attempt}): {str(e)[:300]}")
            if attempt == 2:
                raise


def view(d, width, theme):
    d.execute_cdp_cmd("Emulation.setDeviceMetricsOverride",
                      {"width": width, "height": 900, "deviceScaleFactor": 1,
                       "mobile": width < 500})
    d.execute_cdp_cmd("Emulation.setEmulatedMedia",
                      {"features": [{"name": "prefers-color-scheme", "value": theme}]})


def media_ready(d, timeout=20):
    """Every image loaded and every video's first frame decoded (or why not)."""
    end = time.time() + timeout
    while True:
        state = d.execute_script("""
            const imgs = [...document.images].filter(i => !i.closest('video'));
            return {
              images: imgs.length,
              broken: imgs.filter(i => !(i.complete && i.naturalWidth > 0)).map(i => i.src),
              videos: [...document.querySelectorAll('video')].map(v =>
                  [v.currentSrc, v.readyState, v.videoWidth, v.error ? v.error.code : 0]),
            };""")
        waiting = [v for v in state["videos"] if v[1] < 2 and not v[3]]
        if (not state["broken"] and not waiting) or time.time() > end:
            return state
        time.sleep(0.1)


def too_wide(d):
    return d.execute_script("""
        const w = document.documentElement.clientWidth, out = [];
        for (const e of document.querySelectorAll('body *')) {
          const r = e.getBoundingClientRect();
          if (r.width > 0 && (r.left < -1 || r.right > w + 1))
            out.push(e.tagName + (e.id ? '#' + e.id : '') + ' ' + Math.round(r.right));
        }
        if (document.documentElement.scrollWidth > w + 1)
          out.push('page scrolls sideways: ' + document.documentElement.scrollWidth);
        return out.slice(0, 5);""")


def shot_stats(png):
    from PIL import Image, ImageStat
    img = Image.open(io.BytesIO(png)).convert("RGB")
    colours = len(img.getcolors(1 << 20) or [])
    return colours, sum(ImageStat.Stat(img.convert("L")).mean)


def console_errors(d):
    return [e["message"] for e in d.get_log("browser") if e.get("level") == "SEVERE"]


def page_checks(d, url, name, expect_videos):
    shots = {}
    for width in (375, 1280):
        for theme in ("light", "dark"):
            view(d, width, theme)
            d.get(url)
            where = f"{name} at {width} px, {theme}"
            st = media_ready(d)
            check(st["images"] > 0 or name == "report.html", f"{where}: images shown")
            check(not st["broken"], f"{where}: images that do not load: {st['broken'][:3]}")
            bad = [v for v in st["videos"] if v[1] < 2 or v[2] <= 0 or v[3]]
            check(not bad, f"{where}: videos whose first frame did not decode: {bad[:3]}")
            check(len(st["videos"]) >= expect_videos,
                  f"{where}: {len(st['videos'])} videos, expected {expect_videos}")
            # A phone lays the page out at its own width only when the page
            # says so (the viewport meta); otherwise at 980 px, shrunk.
            layout = d.execute_script("return document.documentElement.clientWidth")
            check(layout == width, f"{where}: laid out {layout} px wide")
            unnamed = d.execute_script("""
                return [...document.querySelectorAll('img, video, svg[role=img]')]
                  .filter(e => !(e.getAttribute(e.tagName == 'IMG' ? 'alt' : 'aria-label')
                                 || '').trim()).map(e => e.outerHTML.slice(0, 80));""")
            check(not unnamed, f"{where}: images without alt text: {unnamed[:3]}")
            wide = too_wide(d)
            check(not wide, f"{where}: wider than the viewport: {wide}")
            errs = console_errors(d)
            check(not errs, f"{where}: console errors: {errs[:3]}")
            dark = d.execute_script("return matchMedia('(prefers-color-scheme: dark)').matches")
            check(dark == (theme == "dark"), f"{where}: the theme was not applied")
            png = d.get_screenshot_as_png()
            colours, brightness = shot_stats(png)
            check(colours > 8, f"{where}: the screenshot is blank ({colours} colours)")
            shots[(width, theme)] = (png, brightness)
        light, dark = shots[(width, "light")], shots[(width, "dark")]
        check(light[0] != dark[0], f"{name} at {width} px: the themes look the same")
        check(light[1] > dark[1] + 50,
              f"{name} at {width} px: the dark theme is not darker ({light[1]:.0f} "
              f"against {dark[1]:.0f})")


def serve(folder):
    """A static web server of `folder` on a free port, in a thread."""
    import functools
    import http.server
    import threading
    class Quiet(http.server.SimpleHTTPRequestHandler):
        def log_message(self, *args):
            pass
    handler = functools.partial(Quiet, directory=folder)
    server = http.server.ThreadingHTTPServer(("127.0.0.1", 0), handler)
    threading.Thread(target=server.serve_forever, daemon=True).start()
    return server


def squash(text):
    return re.sub(r"\s+", " ", text).strip()


def report_checks(d, url, pdf, paper, verdicts):
    view(d, 1280, "light")
    d.get(url)
    heads = d.execute_script(
        "return [...document.querySelectorAll('main h3')].map(h => [h.id, h.textContent])")
    ids = [h[0] for h in heads]
    check(len(heads) >= len(verdicts) + 1, f"report.html: {len(heads)} claim headings")
    check(all(ids) and len(set(ids)) == len(ids), "report.html: claim anchors unique and set")
    toc = d.execute_script("return [...document.querySelectorAll('nav a')].map("
                           "a => a.getAttribute('href'))")
    check(all(f"#{i}" in toc for i in ids), "report.html: the contents list every claim")
    for hid, _ in heads:
        d.execute_script("location.hash = arguments[0]", hid)
        # At the top, or as far down as the page goes (the last ones).
        top, bottom, room, at_end = d.execute_script("""
            const r = document.getElementById(arguments[0]).getBoundingClientRect();
            const e = document.scrollingElement;
            return [r.top, r.bottom, innerHeight,
                    Math.ceil(e.scrollTop + innerHeight) >= e.scrollHeight];""", hid)
        check(top >= -1 and bottom <= room and (top <= 60 or at_end),
              f"report.html#{hid}: the heading is at {top}, not scrolled into view")
    # The paper's labels a claim cites are anchors of claim headings.
    labels = {l.strip() for l in open(paper, encoding="utf-8")
              if l.strip() and not l.startswith("#")}
    pdf_text = squash(subprocess.run(["pdftotext", "-layout", pdf, "-"], capture_output=True,
                                     text=True, check=True).stdout)
    cited = {l for l in labels if re.search(
        r"(Theorem|Lemma|Prop\.|Proposition|Corollary) " + re.escape(l) + r"(?![\w-])",
        pdf_text)}
    check(len(cited) >= 8, f"the PDF cites {len(cited)} of the paper's labels")
    inner = d.execute_script("return [...document.querySelectorAll('main h3 [id]')].map("
                             "e => e.id)")
    for label in sorted(cited):
        check(label in ids or label in inner,
              f"report.html#{label}: no claim heading has this anchor")
    # The same claims and verdicts as the PDF.
    dom = squash(d.execute_script("return document.body.innerText"))
    for claim, _, verdict in verdicts:
        check(squash(claim) in pdf_text, f"the PDF lacks the claim {claim!r}")
        check(squash(claim) in dom, f"report.html lacks the claim {claim!r}")
    sentences = re.findall(r"\b(?:holds|contradicted|confirmed|differs|consistent)[^:;]{0,40}"
                           r": [^;]{1,200}; \d+ (?:configurations or steps|runs) tried\.",
                           pdf_text)
    check(len(sentences) >= len(verdicts), f"the PDF's verdicts: {len(sentences)} found")
    for s in sentences:
        check(s in dom, f"report.html lacks the PDF's verdict {s!r}")


def main():
    jam, readme, paper, verdicts_path = sys.argv[1:5]
    try:
        import selenium  # noqa: F401
    except ImportError:
        print("skipped: python3-selenium is missing (tools/bootstrap installs it)")
        return 77
    if not shutil.which("chromedriver") or not (shutil.which("chromium") or
                                                 shutil.which("chromium-browser")):
        print("skipped: chromium and chromium-driver are missing (tools/bootstrap installs them)")
        return 77
    verdicts = []
    for line in open(verdicts_path, encoding="utf-8"):
        if line.strip() and not line.startswith("#"):
            verdicts.append(tuple(line.rstrip("\n").split("\t")))
    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, "g")
        r = subprocess.run([jam, "gallery", "-o", out, readme], capture_output=True, text=True)
        check(r.returncode == 0, f"jamscope gallery exited {r.returncode}: {r.stderr}")
        if r.returncode:
            return 1
        html, index = os.path.join(out, "report.html"), os.path.join(out, "index.html")
        size = os.path.getsize(html)
        print(f"report.html {size} bytes, index.html {os.path.getsize(index)} bytes")
        check(size < 2 << 20, f"report.html is {size} bytes, over 2 MB")
        again = os.path.join(tmp, "again.html")
        t0 = time.time()
        r = subprocess.run([jam, "report", "-o", again], capture_output=True)
        t_html = time.time() - t0
        check(r.returncode == 0 and open(again, "rb").read() == open(html, "rb").read(),
              "report -o report.html gives the same bytes twice")
        t0 = time.time()
        subprocess.run([jam, "report", "-o", os.path.join(tmp, "again.pdf")], check=True)
        print(f"report: {t_html:.2f} s as HTML, {time.time() - t0:.2f} s as PDF")
        if shutil.which("tidy"):
            for page in (html, index):
                t = subprocess.run(["tidy", "-errors", "-q", page], capture_output=True,
                                   text=True)
                check(t.returncode == 0, f"{os.path.basename(page)} does not validate: "
                      f"{t.stderr[:300]}")
        else:
            print("tidy is missing: the pages were not validated")
        gifs_with_video = len(re.findall(r"<video", open(index, encoding="utf-8").read()))
        check(gifs_with_video >= 5, f"index.html shows {gifs_with_video} videos")
        index_text = open(index, encoding="utf-8").read()
        check('href="report.html"' in index_text and 'href="report.pdf"' in index_text,
              "index.html links the report")
        check("jamscope diagram --init 0011011100010" in index_text,
              "index.html shows the commands")
        d = browser(tmp)
        server = serve(out)
        try:
            # From a static web server as from disk.
            view(d, 1280, "light")
            d.get(f"http://127.0.0.1:{server.server_address[1]}/index.html")
            st = media_ready(d)
            errs = console_errors(d)
            check(st["images"] > 0 and not st["broken"] and
                  all(v[1] >= 2 and v[2] > 0 for v in st["videos"]) and
                  len(st["videos"]) == gifs_with_video and not errs,
                  f"index.html over http: {st['broken'][:3]} {st['videos'][:2]} {errs[:2]}")
            page_checks(d, "file://" + index, "index.html", gifs_with_video)
            page_checks(d, "file://" + html, "report.html", 0)
            report_checks(d, "file://" + html, os.path.join(out, "report.pdf"), paper,
                          verdicts)
        finally:
            d.quit()
            server.shutdown()
    print(f"{len(problems)} problems" if problems else "web pages: all checks passed")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
