"""Open every page of the built book in headless Chromium and check what a reader would see.

    python tools/check_html.py [_build/html] [--screenshots DIR] [--page GLOB ...]

The pages are served from a local HTTP server (127.0.0.1) and opened one after the
other in one headless Chromium, driven through the DevTools protocol. After the
page has loaded and MathJax has finished typesetting, a page fails if it has

- a display equation or a prose table wider than its column at 1280 px (cut off at the page
  width), or, at 400 px (a phone), wider than its column and not in a horizontally scrollable box;
- e-notation in prose or tables (``2.5679e+07``, ``3.19e-14``: a number as Python prints it,
  in a text node outside code blocks, math and stream outputs); every offender is listed;
- an image without alt text (no ``alt``, an empty one, or one that is only a file name);
- unrendered math: a math element MathJax did not typeset, a MathJax error, or raw
  ``$$``, ``\\(``, ``\\[``, ``\\begin{``, ``$\\cmd...$`` left in the text;
- a missing image (not loaded, or a src that does not exist), or any local request
  that fails (404 for a script, stylesheet, font, ...);
- a broken internal link: an href to a missing file or a missing #anchor;
- a failed glue (``glue-missing`` markers from tools/glue_deps.py) or any Sphinx
  warning kept in the page (``system-message``);
- a Python error in an output (traceback output, ``Traceback (most recent call last)``,
  ``SomeError:`` lines in outputs, papermill's exception banner);
- a request to a non-local URL (a CDN script, stylesheet, font, ...): the book works offline;
- an uncaught JavaScript exception.

Every page is checked at 1280 px and again at 400 px (``--screenshots`` saves both:
``page.png`` and ``page.400px.png``). It prints each problem as ``page: kind: detail``, all of
them (the check does not stop at the first), and exits 1 if there is any.
Chromium is Debian's ``chromium``, or named with ``--chromium PATH`` / ``$CHROMIUM``; when it is
missing it is installed with apt-get (as root) only if ``FLOORBOOK_INSTALL_CHROMIUM=1`` (CI).
"""

from __future__ import annotations

import argparse
import asyncio
import base64
import fnmatch
import functools
import http.server
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
import threading
import time
import urllib.parse
import urllib.request
from dataclasses import dataclass
from pathlib import Path

from tornado.websocket import websocket_connect

CHROMIUM_FLAGS = [
    "--headless",
    "--no-sandbox",
    "--disable-gpu",
    "--disable-quic",
    "--no-first-run",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
    "--disable-extensions",
    "--disable-dev-shm-usage",
    "--hide-scrollbars",
    "--mute-audio",
    "--window-size=1280,900",
    "--remote-debugging-port=0",
]
SKIP_DIRS = {"_static", "_sources", "_images", "_downloads", "_sphinx_design_static"}
LOCAL_SCHEMES = ("data:", "blob:", "about:", "chrome:", "chrome-extension:", "devtools:")

# Runs in the page after load; returns the problems it can see in the DOM.
PAGE_CHECK_JS = r"""
(async () => {
  const problems = [];
  const add = (kind, detail) => problems.push([kind, String(detail).slice(0, 200)]);
  // images: make lazy ones load, then wait for all
  const imgs = Array.from(document.images);
  imgs.forEach(i => { if (i.loading === 'lazy') i.loading = 'eager'; });
  await Promise.race([
    Promise.all(imgs.map(i => i.complete ? null : new Promise(r => { i.onload = i.onerror = r; }))),
    new Promise(r => setTimeout(r, 5000)),
  ]);
  for (const i of imgs) {
    if (!i.complete || i.naturalWidth === 0) add('missing image', i.getAttribute('src'));
    // alt text a reader (or a screen reader) can use: not absent, not empty, not a file name
    const alt = (i.getAttribute('alt') || '').trim();
    if (!alt || /^[^\s]*\.(png|svg|jpe?g|gif|webp)$/i.test(alt)) {
      add('image without alt text', `${i.getAttribute('src')} (alt=${JSON.stringify(i.getAttribute('alt'))})`);
    }
  }
  // math
  const mj = window.MathJax;
  const mathEls = Array.from(document.querySelectorAll('.math, span.math, div.math'));
  if (mathEls.length && !(mj && mj.startup)) add('unrendered math', 'MathJax did not load on a page with math');
  for (const m of mathEls) {
    if (!m.querySelector('mjx-container')) add('unrendered math', m.textContent.trim());
  }
  for (const e of document.querySelectorAll('mjx-merror, [data-mjx-error]')) {
    add('unrendered math', 'MathJax error: ' + (e.getAttribute('data-mjx-error') || e.textContent));
  }
  for (const e of document.querySelectorAll('mjx-assistive-mml mtext[mathcolor="red"], math mtext[mathcolor="red"]')) {
    add('unrendered math', 'undefined TeX macro: ' + e.textContent);  // MathJax's noundefined package
  }
  // tables wider than the text column are cut off (or hidden behind a scroll bar)
  for (const t of document.querySelectorAll('table')) {
    if (t.closest('.cell_output, .output')) continue;  // notebook outputs scroll by design
    const box = t.parentElement;
    if (box && box.scrollWidth > box.clientWidth + 2) {
      const where = t.id || (t.closest('[id]') || {}).id || '?';
      add('table too wide', `table #${where} is ${box.scrollWidth} px wide in a ${box.clientWidth} px column`);
    }
  }
  // display equations wider than their column are cut off (or hidden behind a scroll bar)
  for (const d of document.querySelectorAll('div.math')) {
    const m = d.querySelector('mjx-container[display="true"] mjx-math');
    if (!m) continue;
    const w = m.getBoundingClientRect().width, box = d.getBoundingClientRect().width;
    if (w > box + 2) {
      const where = d.id || (d.closest('[id]') || {}).id || '?';
      add('math too wide', `display equation #${where} is ${Math.round(w)} px wide in a ${Math.round(box)} px column`);
    }
  }
  const skip = 'script,style,pre,code,textarea,mjx-container,.highlight,kbd,samp,.math,' +
               '.cell_output,.system-message,.glue-missing';
  const walker = document.createTreeWalker(document.body, NodeFilter.SHOW_TEXT);
  const raw = [/\$\$/, /\\\(/, /\\\[/, /\\begin\{/, /\$[^$\s][^$]*\\[A-Za-z]+[^$]*\$/];
  const ENOTATION = /(?<![\w.])[-+\u2212]?\d+(?:\.\d*)?[eE][-+\u2212]?\d+(?![\w.])/g;
  // e-notation: prose and tables, notebook output tables too; not code, math or stream outputs
  const skipE = 'script,style,pre,code,textarea,mjx-container,.highlight,kbd,samp,.math,' +
                '.system-message,.glue-missing,.sig';  // .sig: a Python signature is code
  for (let n = walker.nextNode(); n; n = walker.nextNode()) {
    const el = n.parentElement;
    if (!el || el.closest(skipE)) continue;
    const t = n.textContent;
    if (!el.closest(skip) && raw.some(r => r.test(t))) add('unrendered math', 'raw TeX in text: ' + t.trim());
    // e-notation as Python prints it (2.5679e+07, 3.19e-14, 0.0e+00): every one is listed
    for (const m of t.matchAll(ENOTATION)) {
      const at = m.index, ctx = t.slice(Math.max(0, at - 30), at + m[0].length + 30);
      add('e-notation', `${m[0].trim()} in "${ctx.replace(/\s+/g, ' ').trim()}"`);
    }
  }
  // glue and Sphinx warnings kept in the page
  for (const e of document.querySelectorAll('.glue-missing')) add('failed glue', e.textContent);
  for (const e of document.querySelectorAll('.pasted-text, .pasted-inline')) {
    if (/\bnp\.\w+\(|<\w+ object at 0x/.test(e.textContent)) add('failed glue', 'shows a Python repr: ' + e.textContent);
  }
  for (const e of document.querySelectorAll('.system-message')) {
    add('build warning in page', e.textContent.replace(/\s+/g, ' ').trim());
  }
  // Python errors in outputs
  for (const e of document.querySelectorAll('.output.traceback, .output.error, [class*="ipythontb"]')) {
    add('python error in output', e.textContent.trim().split('\n').slice(-1)[0] || e.textContent.trim());
  }
  for (const e of document.querySelectorAll('.cell_output, .output')) {
    const t = e.textContent;
    const m = t.match(/Traceback \(most recent call last\)|^\s*[A-Za-z_.]*(Error|Exception): .*$/m);
    if (m && !e.matches('.traceback, .error')) add('python error in output', m[0].trim());
  }
  if (document.getElementById('papermill-error-cell') ||
      /An Exception was encountered at/.test(document.body.textContent)) {
    add('python error in output', 'papermill: an exception was encountered while executing the notebook');
  }
  // links and anchors, resolved by the browser
  const links = [];
  for (const a of document.querySelectorAll('a[href]')) {
    const h = a.getAttribute('href');
    if (!h || h.startsWith('javascript:') || h.startsWith('mailto:')) continue;
    links.push([h, a.href]);
  }
  const ids = Array.from(document.querySelectorAll('[id]')).map(e => e.id)
      .concat(Array.from(document.querySelectorAll('a[name]')).map(e => e.getAttribute('name')));
  return JSON.stringify({problems, links, ids});
})()
"""


#: the width of a phone: a page is checked again at this width
NARROW_PX = 400

# Runs at NARROW_PX: a display equation or prose table wider than its column must sit in a box
# the reader can scroll sideways (overflow-x auto/scroll) that itself fits the column.
NARROW_CHECK_JS = r"""
(() => {
  const problems = [];
  const add = (kind, detail) => problems.push([kind, String(detail).slice(0, 200)]);
  const column = el => {  // the text column: the article, else the body
    const a = el.closest('article, .bd-article, main') || document.body;
    return a.getBoundingClientRect();
  };
  const scrollBox = (el, stop) => {  // the nearest box from el up to stop that scrolls sideways
    for (let e = el; e; e = e.parentElement) {
      const o = getComputedStyle(e).overflowX;
      if ((o === 'auto' || o === 'scroll') && e.scrollWidth > e.clientWidth) return e;
      if (e === stop) break;
    }
    return null;
  };
  const fits = (box, col) => box.getBoundingClientRect().right <= col.right + 2 &&
                             box.getBoundingClientRect().left >= col.left - 2;
  for (const d of document.querySelectorAll('div.math')) {
    const m = d.querySelector('mjx-container[display="true"] mjx-math');
    if (!m) continue;
    const col = column(d), w = m.getBoundingClientRect().width;
    if (w <= d.getBoundingClientRect().width + 2 && m.getBoundingClientRect().right <= col.right + 2) continue;
    const box = scrollBox(m, d.parentElement);
    if (!box || !fits(box, col)) {
      const where = d.id || (d.closest('[id]') || {}).id || '?';
      add('math not scrollable at NARROW px', `display equation #${where} is ${Math.round(w)} px wide in a ${Math.round(col.width)} px column and cannot be scrolled`);
    }
  }
  for (const t of document.querySelectorAll('table')) {
    if (t.closest('.cell_output, .output')) continue;
    const col = column(t), w = t.getBoundingClientRect().width;
    if (w <= col.width + 2 && t.getBoundingClientRect().right <= col.right + 2) continue;
    const box = scrollBox(t, t.parentElement && t.parentElement.parentElement);
    if (!box || !fits(box, col)) {
      const where = t.id || (t.closest('[id]') || {}).id || '?';
      add('table not scrollable at NARROW px', `table #${where} is ${Math.round(w)} px wide in a ${Math.round(col.width)} px column and cannot be scrolled`);
    }
  }
  return JSON.stringify({problems});
})()
""".replace("NARROW", str(NARROW_PX))


@dataclass
class Problem:
    page: str
    kind: str
    detail: str

    def __str__(self) -> str:
        return f"{self.page}: {self.kind}: {self.detail}"


# ----------------------------------------------------------------------------- chromium


INSTALL_ENV = "FLOORBOOK_INSTALL_CHROMIUM"  # "1": apt-get install chromium when missing (CI)


def find_chromium(explicit: str | None = None, install: bool | None = None) -> str:
    """Path of a Chromium binary. When there is none, Debian's chromium is installed with apt-get
    only if asked: ``install=True`` or ``FLOORBOOK_INSTALL_CHROMIUM=1`` (which ``.ci/run`` sets)."""
    for cand in (explicit, os.environ.get("CHROMIUM"), "chromium", "chromium-browser"):
        if cand and shutil.which(cand):
            return shutil.which(cand)
    if install is None:
        install = os.environ.get(INSTALL_ENV, "") == "1"
    if not install:
        raise RuntimeError(
            "chromium not found. Install Debian's chromium (`sudo apt-get install chromium`), "
            "or name a binary with --chromium PATH or CHROMIUM=PATH, or let this tool install it "
            f"with apt-get (as root) by setting {INSTALL_ENV}=1"
        )
    if os.geteuid() != 0:
        raise RuntimeError(
            "chromium not found and not root: install it with `sudo apt-get install chromium` "
            "or pass --chromium PATH"
        )
    print("chromium not found: installing Debian's chromium with apt-get ...", flush=True)
    env = dict(os.environ, DEBIAN_FRONTEND="noninteractive")
    for cmd in (["apt-get", "update", "-qq"], ["apt-get", "install", "-y", "-qq", "chromium"]):
        res = subprocess.run(cmd, env=env, capture_output=True, text=True)
        if res.returncode != 0:
            raise RuntimeError(
                f"`{' '.join(cmd)}` failed ({res.returncode}):\n{res.stderr[-2000:]}"
            )
    path = shutil.which("chromium")
    if not path:
        raise RuntimeError("apt-get installed chromium but no `chromium` is on PATH")
    return path


class Browser:
    """One headless Chromium with one page, driven over the DevTools protocol."""

    def __init__(self, binary: str):
        self.profile = tempfile.mkdtemp(prefix="check-html-chromium-")
        self.proc = subprocess.Popen(
            [binary, *CHROMIUM_FLAGS, f"--user-data-dir={self.profile}", "about:blank"],
            stdout=subprocess.DEVNULL,
            stderr=subprocess.PIPE,
        )
        port_file = Path(self.profile) / "DevToolsActivePort"
        deadline = time.monotonic() + 30
        while not (port_file.exists() and port_file.read_text().count("\n") >= 1):
            if self.proc.poll() is not None:
                err = self.proc.stderr.read().decode(errors="replace")[-2000:]
                raise RuntimeError(f"chromium exited ({self.proc.returncode}) at start:\n{err}")
            if time.monotonic() > deadline:
                self.close()
                raise RuntimeError("chromium did not open its DevTools port within 30 s")
            time.sleep(0.05)
        self.port = int(port_file.read_text().split()[0])
        targets = json.load(urllib.request.urlopen(f"http://127.0.0.1:{self.port}/json/list"))
        pages = [t for t in targets if t.get("type") == "page"]
        if not pages:
            req = urllib.request.Request(
                f"http://127.0.0.1:{self.port}/json/new?about:blank", method="PUT"
            )
            pages = [json.load(urllib.request.urlopen(req))]
        self.ws_url = pages[0]["webSocketDebuggerUrl"]
        self.ws = None
        self.next_id = 0
        self.pending: dict[int, asyncio.Future] = {}
        self.events: list[dict] = []
        self.waiters: list[tuple[str, asyncio.Future]] = []

    async def connect(self) -> None:
        self.ws = await websocket_connect(self.ws_url, max_message_size=512 * 2**20)
        self.reader = asyncio.ensure_future(self._read())

    async def _read(self) -> None:
        while True:
            msg = await self.ws.read_message()
            if msg is None:
                for fut in self.pending.values():
                    if not fut.done():
                        fut.set_exception(RuntimeError("DevTools connection closed"))
                return
            data = json.loads(msg)
            if "id" in data:
                fut = self.pending.pop(data["id"], None)
                if fut and not fut.done():
                    if "error" in data:
                        fut.set_exception(RuntimeError(f"DevTools error: {data['error']}"))
                    else:
                        fut.set_result(data.get("result", {}))
            else:
                self.events.append(data)
                for method, fut in list(self.waiters):
                    if data.get("method") == method and not fut.done():
                        fut.set_result(data)

    async def send(self, method: str, timeout: float = 60, **params) -> dict:
        self.next_id += 1
        fut = asyncio.get_running_loop().create_future()
        self.pending[self.next_id] = fut
        await self.ws.write_message(
            json.dumps({"id": self.next_id, "method": method, "params": params})
        )
        return await asyncio.wait_for(fut, timeout)

    def expect(self, method: str) -> asyncio.Future:
        fut = asyncio.get_running_loop().create_future()
        self.waiters.append((method, fut))
        return fut

    def close(self) -> None:
        if self.ws is not None:
            self.ws.close()
        if self.proc.poll() is None:
            self.proc.terminate()
            try:
                self.proc.wait(10)
            except subprocess.TimeoutExpired:
                self.proc.kill()
                self.proc.wait()
        shutil.rmtree(self.profile, ignore_errors=True)


# ----------------------------------------------------------------------------- server


class _QuietHandler(http.server.SimpleHTTPRequestHandler):
    def log_message(self, *args) -> None:
        pass


def serve(directory: Path) -> tuple[http.server.ThreadingHTTPServer, str]:
    handler = functools.partial(_QuietHandler, directory=str(directory))
    server = http.server.ThreadingHTTPServer(("127.0.0.1", 0), handler)
    threading.Thread(target=server.serve_forever, daemon=True).start()
    return server, f"http://127.0.0.1:{server.server_address[1]}"


# ----------------------------------------------------------------------------- checks


_ID_RE = re.compile(r"""\b(?:id|name)\s*=\s*["']([^"']+)["']""")


class AnchorIndex:
    """The ids of each local HTML file (as written by Sphinx), read once each."""

    def __init__(self, root: Path):
        self.root = root
        self.cache: dict[Path, set[str]] = {}

    def ids(self, path: Path) -> set[str]:
        if path not in self.cache:
            import html

            text = path.read_text(errors="replace")
            self.cache[path] = {html.unescape(m) for m in _ID_RE.findall(text)}
        return self.cache[path]


def check_links(page: str, links, page_ids, origin: str, root: Path, anchors: AnchorIndex):
    problems = []
    seen = set()
    for raw, resolved in links:
        if (raw, resolved) in seen:
            continue
        seen.add((raw, resolved))
        if not resolved.startswith(origin + "/"):
            continue  # external link: not followed (offline)
        parsed = urllib.parse.urlsplit(resolved)
        rel = urllib.parse.unquote(parsed.path).lstrip("/")
        target = root / rel
        if target.is_dir():
            target = target / "index.html"
        if not target.is_file():
            problems.append(Problem(page, "broken link", f"{raw} (no file {rel or '/'})"))
            continue
        frag = urllib.parse.unquote(parsed.fragment)
        if not frag or target.suffix not in (".html", ".htm"):
            continue
        ids = set(page_ids) if target == root / page else anchors.ids(target)
        if frag not in ids:
            problems.append(
                Problem(
                    page, "broken link", f"{raw} (no anchor #{frag} in {target.relative_to(root)})"
                )
            )
    return problems


_REFRESH_RE = re.compile(
    r"""<meta[^>]+http-equiv=["']refresh["'][^>]*content=["'][^"']*url=([^"'>]+)""", re.I
)


def redirect_target(root: Path, page: str) -> str | None:
    """The URL of a pure redirect page (``<meta http-equiv="refresh">``), else None."""
    text = (root / page).read_text(errors="replace")[:2000]
    m = _REFRESH_RE.search(text)
    return m.group(1).strip() if m and "<body" not in text.lower() else None


async def check_page(
    browser: Browser,
    origin: str,
    root: Path,
    page: str,
    anchors: AnchorIndex,
    screenshots: Path | None,
    timeout: float,
) -> list[Problem]:
    target = redirect_target(root, page)
    if target is not None:  # e.g. index.html -> book/intro.html: check where it points
        resolved = urllib.parse.urljoin(f"{origin}/{page}", target)
        return check_links(page, [(target, resolved)], [], origin, root, anchors)
    browser.events.clear()
    url = f"{origin}/{urllib.parse.quote(page)}"
    loaded = browser.expect("Page.loadEventFired")
    await browser.send("Page.navigate", url=url)
    problems: list[Problem] = []
    try:
        await asyncio.wait_for(loaded, timeout)
    except TimeoutError:
        problems.append(Problem(page, "timeout", f"page did not finish loading in {timeout:.0f} s"))
    # let MathJax finish its first typeset, and fonts load
    wait_js = """(async () => {
        const t = new Promise(r => setTimeout(() => r('timeout'), MS));
        const mj = (window.MathJax && MathJax.startup && MathJax.startup.promise) || Promise.resolve();
        const r = await Promise.race([mj.then(() => 'ok'), t]);
        if (document.fonts) await Promise.race([document.fonts.ready, t]);
        return r; })()""".replace("MS", str(int(timeout * 1000)))
    res = await browser.send(
        "Runtime.evaluate", expression=wait_js, awaitPromise=True, returnByValue=True
    )
    if res.get("result", {}).get("value") == "timeout":
        problems.append(
            Problem(page, "unrendered math", f"MathJax did not finish within {timeout:.0f} s")
        )
    res = await browser.send(
        "Runtime.evaluate", expression=PAGE_CHECK_JS, awaitPromise=True, returnByValue=True
    )
    if "exceptionDetails" in res:
        raise RuntimeError(f"{page}: page check script failed: {res['exceptionDetails']}")
    data = json.loads(res["result"]["value"])
    problems += [Problem(page, kind, detail) for kind, detail in data["problems"]]
    problems += check_links(page, data["links"], data["ids"], origin, root, anchors)

    # network: non-local requests, failed local requests
    types = {}
    for ev in browser.events:
        m, p = ev.get("method"), ev.get("params", {})
        if m == "Network.requestWillBeSent":
            req_url = p["request"]["url"]
            types[p["requestId"]] = (p.get("type", "Other"), req_url)
            if not (req_url.startswith(origin + "/") or req_url.startswith(LOCAL_SCHEMES)):
                problems.append(
                    Problem(page, "non-local request", f"{p.get('type', 'Other')} {req_url}")
                )
        elif m == "Network.responseReceived":
            status = p["response"]["status"]
            if (
                status >= 400
                and p["response"]["url"].startswith(origin + "/")
                and p["response"]["url"] != origin + "/favicon.ico"  # asked for by Chromium itself
            ):
                problems.append(
                    Problem(
                        page,
                        "missing file",
                        f"HTTP {status} for {p.get('type', '')} {p['response']['url'][len(origin) :]}",
                    )
                )
        elif m == "Network.loadingFailed":
            kind, req_url = types.get(p["requestId"], ("Other", "?"))
            if req_url.startswith(origin + "/") and not p.get("canceled"):
                problems.append(
                    Problem(
                        page,
                        "missing file",
                        f"{kind} {req_url[len(origin) :]}: {p.get('errorText')}",
                    )
                )
        elif m == "Runtime.exceptionThrown":
            d = p.get("exceptionDetails", {})
            text = d.get("exception", {}).get("description") or d.get("text", "")
            problems.append(
                Problem(page, "javascript error", text.splitlines()[0] if text else "?")
            )

    stem = page.replace("/", "__").removesuffix(".html")
    if screenshots is not None:
        await _screenshot(browser, 1280, screenshots / f"{stem}.png")
    # the same page on a phone: wide equations and tables must scroll inside the column
    await browser.send(
        "Emulation.setDeviceMetricsOverride",
        width=NARROW_PX,
        height=900,
        deviceScaleFactor=1,
        mobile=False,
    )
    try:
        await asyncio.sleep(0.3)  # let the layout settle at the new width
        res = await browser.send("Runtime.evaluate", expression=NARROW_CHECK_JS, returnByValue=True)
        if "exceptionDetails" in res:
            raise RuntimeError(f"{page}: narrow check script failed: {res['exceptionDetails']}")
        narrow = json.loads(res["result"]["value"])["problems"]
        problems += [Problem(page, kind, detail) for kind, detail in narrow]
        if screenshots is not None:
            await _screenshot(browser, NARROW_PX, screenshots / f"{stem}.{NARROW_PX}px.png")
    finally:
        await browser.send("Emulation.clearDeviceMetricsOverride")
    # de-duplicate
    unique = {(p.kind, p.detail): p for p in problems}
    return list(unique.values())


async def _screenshot(browser: Browser, width: int, out: Path) -> None:
    """A full-page PNG at ``width`` CSS px: a viewport as tall as the page lays it out."""
    await browser.send(
        "Emulation.setDeviceMetricsOverride",
        width=width,
        height=900,
        deviceScaleFactor=1,
        mobile=False,
    )
    await asyncio.sleep(0.2)
    metrics = await browser.send("Page.getLayoutMetrics")
    size = metrics.get("cssContentSize") or metrics["contentSize"]
    height = max(900, min(int(size["height"]), 16000))
    await browser.send(
        "Emulation.setDeviceMetricsOverride",
        width=width,
        height=height,
        deviceScaleFactor=1,
        mobile=False,
    )
    await asyncio.sleep(0.2)
    shot = await browser.send("Page.captureScreenshot", format="png")
    out.write_bytes(base64.b64decode(shot["data"]))


def list_pages(root: Path, patterns: list[str]) -> list[str]:
    pages = []
    for f in sorted(root.rglob("*.html")):
        rel = f.relative_to(root).as_posix()
        if set(Path(rel).parts[:-1]) & SKIP_DIRS:
            continue
        if patterns and not any(fnmatch.fnmatch(rel, pat) for pat in patterns):
            continue
        pages.append(rel)
    return pages


async def _check_all(root: Path, pages, binary, screenshots, timeout, verbose):
    server, origin = serve(root)
    browser = Browser(binary)
    problems: list[Problem] = []
    try:
        await browser.connect()
        for domain in ("Page", "Network", "Runtime"):
            await browser.send(f"{domain}.enable")
        await browser.send("Network.setCacheDisabled", cacheDisabled=True)
        anchors = AnchorIndex(root)
        for page in pages:
            t0 = time.monotonic()
            found = await check_page(browser, origin, root, page, anchors, screenshots, timeout)
            problems += found
            if verbose:
                state = "ok" if not found else f"{len(found)} problem(s)"
                print(f"  {page}: {state} ({time.monotonic() - t0:.1f} s)", flush=True)
    finally:
        browser.close()
        server.shutdown()
    return problems


def check(
    root: Path,
    *,
    pages: list[str] | None = None,
    screenshots: Path | None = None,
    chromium: str | None = None,
    timeout: float = 30,
    verbose: bool = False,
) -> list[Problem]:
    """Check the pages under ``root`` (all HTML pages if ``pages`` is None); return the problems."""
    root = Path(root).resolve()
    if not root.is_dir():
        raise FileNotFoundError(f"{root}: no such directory (build the book first: make book)")
    pages = list_pages(root, []) if pages is None else pages
    if not pages:
        raise FileNotFoundError(f"{root}: no HTML pages to check")
    if screenshots is not None:
        screenshots.mkdir(parents=True, exist_ok=True)
    binary = find_chromium(chromium)
    return asyncio.run(_check_all(root, pages, binary, screenshots, timeout, verbose))


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument(
        "html", nargs="?", default="_build/html", type=Path, help="built HTML (default _build/html)"
    )
    ap.add_argument(
        "--screenshots", type=Path, metavar="DIR", help="save a full-page PNG of every page here"
    )
    ap.add_argument(
        "--page", action="append", default=[], metavar="GLOB", help="check only matching pages"
    )
    ap.add_argument(
        "--chromium",
        help="Chromium binary (default: $CHROMIUM or `chromium`, installed if missing)",
    )
    ap.add_argument("--timeout", type=float, default=30, help="seconds per page (default 30)")
    ap.add_argument(
        "-q", "--quiet", action="store_true", help="do not list the pages as they are checked"
    )
    args = ap.parse_args(argv)
    t0 = time.monotonic()
    try:
        root = args.html.resolve()
        pages = list_pages(root, args.page) if root.is_dir() else None
        if pages is not None and not pages:
            print(f"check_html: no page of {root} matches {args.page}", file=sys.stderr)
            return 2
        print(
            f"checking {len(pages) if pages else 0} pages of {root} in headless Chromium",
            flush=True,
        )
        problems = check(
            root,
            pages=pages,
            screenshots=args.screenshots,
            chromium=args.chromium,
            timeout=args.timeout,
            verbose=not args.quiet,
        )
    except (RuntimeError, FileNotFoundError) as exc:
        print(f"check_html: {exc}", file=sys.stderr)
        return 2
    secs = time.monotonic() - t0
    if args.screenshots:
        print(f"screenshots in {args.screenshots}")
    if problems:
        print(
            f"\n{len(problems)} problem(s) in {len({p.page for p in problems})} of {len(pages)} pages:",
            file=sys.stderr,
        )
        for p in problems:
            print("  " + str(p), file=sys.stderr)
        return 1
    print(f"all {len(pages)} pages OK ({secs:.1f} s)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
