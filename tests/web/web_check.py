#!/usr/bin/env python3
"""End-to-end test of the browser build in headless Chromium.

Loads femxdem-explorer.html from a localhost server with femxdem-tiny and
three load steps requested (?scene=femxdem-tiny&steps=3), drives the page over the
DevTools protocol (--remote-debugging-pipe: no extra packages), and checks:
  1. the engine ran in WebAssembly: the page's event log (window.femxdemLog)
     reports the 32 Gauss points and step 1 at e11 = 100 * load_step % (the
     imposed axial strain after one nominal load step of the scene), on its
     own thread: the page is cross-origin isolated and drew frames while
     steps 1-3 computed;
  2. a real mouse click (Input.dispatchMouseEvent) on the position the page
     logged for Gauss point 9 selects element 3, gp 2 and its VE panel shows
     that point's VE of 60 discs;
  3. the screenshot shows the mesh: at least 20 % of the macro view's pixels
     are colour-map colours (saturated; the panels are grey, white, black),
     and the VE view has force-chain colours (red, blue or green segments);
     no row of the Controls panel's widgets passes its edge (the page's
     "view text controls" line, as the desktop's gui_plot_labels.sh reads it).
Then, with --bundled URL2 (?open=/runs/femxdem-tiny&select=3:2), the run
folder bundled with the page is explored without recomputing it:
  4. it opens at its last step (3) with point 9's VE replayed;
  5. a real drag of the timeline slider (pressed at its right end, moved to
     its left end) goes back to step 0, and the VE panel shows point 9's VE
     at step 0 (another DEM step than at step 3);
  6. a click on point 20 (never selected) at step 0 shows its VE there;
  7. a real wheel notch (away) over point 9 zooms the mesh x1.25 about it, and a click
     where that zoom puts point 20 selects it; the mouse over the global
     response plot gives its read-out (zoom_and_readout);
  8. a real click on Export PNG (the macro view at its default 1600 x 1200)
     makes the browser download explorer-step00000-macro-1600x1200.png:
     the file, read from the download folder, is a PNG of that size whose
     mesh fills at least 20 % of it with colour-map pixels (export_download);
  9. the other exports are downloads too (exports_download): a real click
     on Screenshot downloads explorer-step00000.png, the page's canvas
     (its size, the mesh in its macro view); on Export CSV
     explorer-step00000-plots.csv, whose header is the desktop's and whose
     global response is the bundled run's macro.csv; steps 0 to 3 typed in
     Frames (real keys) and a real click on Export frames download
     explorer-frames-macro-step00000-00003.zip, holding 4 stored PNGs
     explorer-frames-macro-step00000-00003/frame-00001.png ... of
     1600 x 1200, steps 0 and 3 different, step 0's the bytes Export PNG
     downloaded at step 0 (check 8); the video tick box is not there
     and the panel says why (--bundled-run DIR: that run's folder).
Then, with --bundled-sg URL3 (?open=/runs/femxdem-tiny-sg&select=3:2), the
same run regularised by the second gradient, bundled too:
  10. it opens at its last step with point 9's VE replayed, and offers the
      double-stress and gradient-gap fields (explore_regularised).
Writes the screenshots to OUT/explorer-web.png and OUT/explorer-web-open.png,
Chromium's output to OUT/chromium.log. Exit status 0 = pass.
  web_check.py URL OUT [--bundled URL2 --bundled-run DIR] [--bundled-sg URL3] [--chromium PATH] [--timeout S]
"""
import argparse
import base64
import csv
import io
import math
import json
import os
import shutil
import subprocess
import sys
import tempfile
import time
import zipfile

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "lib"))
from png_decode import decode_png  # noqa: E402

LOAD_STEP = 0.0005  # assets/scenes/femxdem-tiny.json, macro.load_step
POINT = 9           # element 3, gp 2 (4 * (3 - 1) + (2 - 1))
# The page is asked for STEPS load steps (?steps=3: test-web.sh). One of
# femxdem-tiny takes about half a second in WebAssembly; a page whose engine
# blocks it draws at most one frame per step (the one that shows it), a free
# one several even at the few frames per second of SwiftShader on a busy
# machine.
STEPS = 3
MIN_FRAMES_DURING_STEPS = 2 * STEPS


class Chromium:
    """Headless Chromium driven over its DevTools pipe (fd 3 in, fd 4 out, NUL-separated JSON)."""

    def __init__(self, exe, profile, logfile, width, height):
        to_r, self.to_w = os.pipe()
        self.from_r, from_w = os.pipe()
        cmd = [exe, "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
               "--disable-background-networking", "--disable-component-update", "--disable-sync",
               "--disable-extensions", "--user-data-dir=" + profile, "--use-gl=angle", "--use-angle=swiftshader",
               "--enable-unsafe-swiftshader", "--window-size=%d,%d" % (width, height), "--remote-debugging-pipe",
               "about:blank"]
        self.log = open(logfile, "w")
        self.proc = subprocess.Popen(["bash", "-c", 'exec "$@" 3<&%d 4>&%d' % (to_r, from_w), "bash"] + cmd,
                                     pass_fds=(to_r, from_w), stdout=self.log, stderr=subprocess.STDOUT)
        os.close(to_r)
        os.close(from_w)
        self.buf = b""
        self.next_id = 0
        self.session = None

    def call(self, method, timeout=30, **params):
        self.next_id += 1
        msg = {"id": self.next_id, "method": method, "params": params}
        if self.session and not method.startswith(("Target.", "Browser.")):
            msg["sessionId"] = self.session
        os.write(self.to_w, json.dumps(msg).encode() + b"\0")
        deadline = time.time() + timeout
        while time.time() < deadline:
            while b"\0" in self.buf:
                raw, self.buf = self.buf.split(b"\0", 1)
                reply = json.loads(raw)
                if reply.get("id") == self.next_id:
                    if "error" in reply:
                        raise RuntimeError("%s: %s" % (method, reply["error"]))
                    return reply.get("result", {})
            chunk = os.read(self.from_r, 1 << 20)
            if not chunk:
                raise RuntimeError("chromium closed the pipe (see its log)")
            self.buf += chunk
        raise RuntimeError("%s: no answer in %d s" % (method, timeout))

    def open(self, url):
        target = self.call("Target.createTarget", url="about:blank")["targetId"]
        self.session = self.call("Target.attachToTarget", targetId=target, flatten=True)["sessionId"]
        self.call("Page.enable")
        self.call("Page.navigate", url=url)

    def evaluate(self, expr):
        return self.call("Runtime.evaluate", expression=expr, returnByValue=True)["result"].get("value")

    def close(self):
        self.proc.terminate()
        try:
            self.proc.wait(10)
        except subprocess.TimeoutExpired:
            self.proc.kill()
        self.log.close()


def png_rgb(data):
    """Decodes an 8-bit RGB/RGBA, non-interlaced PNG (what Chromium writes) to (w, h, rows of RGB tuples)."""
    w, h, bpp, rows = decode_png(data)
    return w, h, [[tuple(line[x * bpp:x * bpp + 3]) for x in range(w)] for line in rows]


def click(browser, x, y):
    # ImGui needs to see the pointer over the item for a frame before the press.
    browser.call("Input.dispatchMouseEvent", type="mouseMoved", x=x, y=y)
    time.sleep(0.5)
    browser.call("Input.dispatchMouseEvent", type="mousePressed", x=x, y=y, button="left", clickCount=1)
    time.sleep(0.2)
    browser.call("Input.dispatchMouseEvent", type="mouseReleased", x=x, y=y, button="left", clickCount=1)


def zoom_and_readout(browser, wait_for, failures):
    """Check 7: the instruments in the browser. A real wheel event over point
    9 zooms the mesh about it (the factor Z from the page's log, one notch
    or more as the browser counts them); a real click where the geometry
    of that zoom puts point 20, p' = c + Z (p - c), selects it; the mouse
    over the global response plot gives its read-out."""
    lines = (browser.evaluate("(window.femxdemLog || []).join('\\n')") or "").splitlines()
    pos = {}
    for s in lines:
        t = s.split()
        if len(t) == 5 and t[0] == "gp" and t[2] == "at" and int(t[1]) not in pos:
            pos[int(t[1])] = (int(t[3]), int(t[4]))
    after = len(lines)
    cx, cy = pos[POINT]
    browser.call("Input.dispatchMouseEvent", type="mouseMoved", x=cx, y=cy)
    time.sleep(0.5)
    # One notch turned away (Chromium's 100 px): one zoom step in, as on the desktop.
    browser.call("Input.dispatchMouseEvent", type="mouseWheel", x=cx, y=cy, deltaX=0, deltaY=-100)
    z = float(wait_for(lambda s: s.startswith("macro zoom "), "the wheel to zoom the mesh", after).split()[2])
    if abs(z - 1.25) > 1e-6:
        failures.append("one wheel notch away zoomed the mesh x%g, not x1.25" % z)
    px, py = pos[20]
    qx, qy = round(cx + z * (px - cx)), round(cy + z * (py - cy))
    click(browser, qx, qy)
    wait_for(lambda s: s == "select element 6 gp 1 point 20",
             "a click at point 20's zoomed position (%d, %d, zoom %g) to select it" % (qx, qy, z), after)
    axes = [s for s in (browser.evaluate("(window.femxdemLog || []).join('\\n')") or "").splitlines()
            if s.startswith("plot 0 axes at ")][-1].split()
    x, y, w, h = int(axes[4]), int(axes[5]), int(axes[7]), int(axes[8])
    browser.call("Input.dispatchMouseEvent", type="mouseMoved", x=x + w // 2, y=y + h // 2)
    wait_for(lambda s: s.startswith("hover plot 0 series "), "the global plot's read-out", after)


def page_log(browser):
    return (browser.evaluate("(window.femxdemLog || []).join('\\n')") or "").splitlines()


def page_height(browser):
    """The page's height (the window less the browser's own bars), as the page logged it."""
    page = [s for s in page_log(browser) if s.startswith("page ")][-1]
    return int(page.split()[1].split("x")[1])


def into_view(browser, locate):
    """Scrolls the Controls panel with real wheel notches (Emscripten's GLFW
    hands ImGui the DOM deltaY with its sign reversed, zoom_and_readout)
    until the widget `locate()` finds, (x, y, log length), is in the page."""
    height = page_height(browser)
    x, y, after = locate()
    for _ in range(12):
        if 12 <= y <= height - 12:
            break
        browser.call("Input.dispatchMouseEvent", type="mouseMoved", x=20, y=height // 2)
        time.sleep(0.3)
        browser.call("Input.dispatchMouseEvent", type="mouseWheel", x=20, y=height // 2, deltaX=0,
                     deltaY=-100 if y > height - 12 else 100)
        time.sleep(0.5)
        x, y, after = locate()
    return x, y, after


def logged_at(browser, prefix, xi, what):
    """A locate() for into_view: tokens xi, xi + 1 of the last log line that starts with prefix."""
    def locate():
        lines = page_log(browser)
        hits = [s for s in lines if s.startswith(prefix)]
        if not hits:
            raise RuntimeError("the page shows no %s (no '%s' in its log)" % (what, prefix))
        t = hits[-1].split()
        return int(t[xi]), int(t[xi + 1]), len(lines)
    return locate


def downloaded(folder, name, failures):
    """The bytes of download `name` once Chromium has written it whole, else None."""
    path = os.path.join(folder, name)
    for _ in range(150):
        if os.path.exists(path) and os.path.getsize(path) > 0:
            break
        time.sleep(0.2)
    else:
        failures.append("no %s in the download folder (%s)" % (name, os.listdir(folder)))
        return None
    time.sleep(0.5)  # written whole
    with open(path, "rb") as f:
        return f.read()


def click_download(browser, wait_for, failures, folder, button, line, name):
    """A real click on a logged button ((log prefix, fields, what) for
    logged_at), the page's log line that the export is done, then the
    download's bytes (None, and a failure, if it never came)."""
    x, y, after = into_view(browser, logged_at(browser, *button))
    click(browser, x, y)
    wait_for(lambda s: s == line, "'%s' after the click at %d %d" % (line, x, y), after)
    return downloaded(folder, name, failures)


def key(browser, name, code, text=None):
    """A real key press: keydown (with its character, if any), keyup."""
    down = dict(type="keyDown" if text else "rawKeyDown", key=name, code=name, windowsVirtualKeyCode=code,
                nativeVirtualKeyCode=code)
    if text:
        down["text"] = text
    browser.call("Input.dispatchKeyEvent", **down)
    time.sleep(0.1)
    browser.call("Input.dispatchKeyEvent", type="keyUp", key=name, code=name, windowsVirtualKeyCode=code,
                 nativeVirtualKeyCode=code)
    time.sleep(0.1)


def type_into(browser, x, y, digits):
    """A number field's contents replaced by `digits` (click, Backspaces, digits, Return)."""
    click(browser, x, y)
    time.sleep(0.3)
    for _ in range(4):
        key(browser, "Backspace", 8)
    for d in digits:
        key(browser, "Digit" + d, ord(d), d)
    key(browser, "Enter", 13, "\r")


def saturated(p):
    return max(p) - min(p) > 40


def exports_download(browser, a, wait_for, failures):
    """Check 9: Screenshot, Export CSV and Export frames in the browser are
    downloads, named as on the desktop, of the desktop's pixels, CSV and
    numbered frames (the frames in one stored .zip)."""
    folder = os.path.join(a.out, "downloads")
    lines = page_log(browser)
    view = [s for s in lines if s.startswith("macro view ")][-1].split()
    vx, vy, vw, vh = (int(v) for v in view[2:6])
    page = [s for s in lines if s.startswith("page ")][-1].split()[1]
    pw, ph = (int(v) for v in page.split("x"))

    # Screenshot: the page's canvas as a PNG named by the step shown (0).
    name = "explorer-step00000.png"
    data = click_download(browser, wait_for, failures, folder, ("screenshot button at ", 3, "Screenshot button"),
                          "screenshot %s ok (download)" % name, name)
    if data is not None:
        w, h, rows = png_rgb(data)
        macro = [rows[yy][xx] for yy in range(vy, min(h, vy + vh)) for xx in range(vx, min(w, vx + vw))]
        frac = sum(map(saturated, macro)) / max(1, len(macro))
        print("       download %s: %dx%d (page %dx%d), macro view %.1f %% colour-map pixels" %
              (name, w, h, pw, ph, 100 * frac))
        if (w, h) != (pw, ph):
            failures.append("the screenshot is %dx%d, the page %dx%d" % (w, h, pw, ph))
        if frac < 0.20:
            failures.append("the screenshot's macro view shows no mesh (%.1f %% colour-map pixels)" % (100 * frac))

    # Export CSV: the desktop's columns; the global response is the run's macro.csv.
    name = "explorer-step00000-plots.csv"
    data = click_download(browser, wait_for, failures, folder, ("export csv button at ", 4, "Export CSV button"),
                          "export csv %s ok (download)" % name, name)
    if data is not None:
        text = data.decode()
        header = text.splitlines()[0]
        if header != "plot,series,index,x,y":
            failures.append("the CSV's header is '%s', not the desktop's plot,series,index,x,y" % header)
        rows = list(csv.DictReader(io.StringIO(text)))
        with open(os.path.join(a.bundled_run, "macro.csv")) as f:
            run = list(csv.DictReader(f))
        for series, col, scale in (("q/s3", "q_over_sigma3", 1), ("ev [%]", "eps_v", 100)):
            got = [r for r in rows if r["plot"] == "global response" and r["series"] == series]
            if len(got) != len(run):
                failures.append("the CSV's global response %s has %d rows, macro.csv %d" %
                                (series, len(got), len(run)))
                continue
            for r, m in zip(got, run):
                if not (math.isclose(float(r["x"]), 100 * float(m["eps11"]), rel_tol=1e-9, abs_tol=1e-12) and
                        math.isclose(float(r["y"]), scale * float(m[col]), rel_tol=1e-9, abs_tol=1e-12)):
                    failures.append("CSV %s row %s (%s, %s) is not macro.csv's step %s" %
                                    (series, r["index"], r["x"], r["y"], m["step"]))
                    break
        print("       download %s: %d rows, plots %s" % (name, len(rows), sorted({r["plot"] for r in rows})))

    # Export frames: steps 0 to 3 of the macro view at Export panel's 1600 x 1200.
    wait_for(lambda s: s == "frames video unavailable: a browser has no ffmpeg", "the reason for no video")
    fields = logged_at(browser, "frames from at ", 7, "Export frames fields")
    x, y, after = into_view(browser, fields)
    type_into(browser, x, y, "3")
    line = wait_for(lambda s: s.startswith("frames from at ") and s.endswith(" steps 0 3"),
                    "steps 0 to 3 typed in Frames", after)
    x, y, after = into_view(browser, logged_at(browser, "frames from at ", 11, "Export frames button"))
    click(browser, x, y)
    wait_for(lambda s: s == "frames start steps 0 to 3", "Export frames to start (at %d %d)" % (x, y), after)
    folder_name = "explorer-frames-macro-step00000-00003"
    name = folder_name + ".zip"
    wait_for(lambda s: s == "frames done %s 4: archive %s (download)" % (folder_name, name),
             "the frames' archive", after)
    data = downloaded(folder, name, failures)
    if data is not None:
        z = zipfile.ZipFile(io.BytesIO(data))
        bad = z.testzip()
        if bad is not None:
            failures.append("%s: %s fails its CRC" % (name, bad))
        want = ["%s/frame-%05d.png" % (folder_name, k) for k in range(1, 5)]
        if z.namelist() != want:
            failures.append("%s holds %s, not %s" % (name, z.namelist(), want))
        stored = all(i.compress_type == zipfile.ZIP_STORED for i in z.infolist())
        if not stored:
            failures.append("%s has compressed entries (want stored)" % name)
        pngs = [z.read(n) for n in z.namelist()]
        sizes = [decode_png(p)[:2] for p in pngs]
        print("       download %s: %d files, stored %s, sizes %s" % (name, len(pngs), stored, sizes))
        if any(sz != (1600, 1200) for sz in sizes):
            failures.append("%s: frames of sizes %s, not 1600x1200" % (name, sizes))
        if len(pngs) == 4 and pngs[0] == pngs[3]:
            failures.append("%s: the frames of steps 0 and 3 are the same picture" % name)
        # Step 0's frame is the panel Export PNG drew at step 0 (check 8): the same renderer and encoder.
        with open(os.path.join(folder, "explorer-step00000-macro-1600x1200.png"), "rb") as f:
            if pngs and pngs[0] != f.read():
                failures.append("%s: frame 1 (step 0) is not the Export PNG of step 0" % name)


def export_download(browser, a, wait_for, failures):
    """Check 8: Export panel in the browser is a download of the panel drawn
    at W x H, by the desktop's encoder."""
    folder = os.path.join(a.out, "downloads")
    shutil.rmtree(folder, ignore_errors=True)
    os.makedirs(folder)
    browser.call("Browser.setDownloadBehavior", behavior="allow", downloadPath=folder)
    def button():
        lines = (browser.evaluate("(window.femxdemLog || []).join('\\n')") or "").splitlines()
        widgets = [s for s in lines if s.startswith("export panel combo at ")]
        if not widgets:
            raise RuntimeError("the page shows no Export panel (no 'export panel combo at' in its log)")
        w = widgets[-1].split()
        return int(w[16]), int(w[17]), len(lines)

    bx, by, after = button()
    # The page's height (the window less the browser's own bars).
    page = [s for s in (browser.evaluate("(window.femxdemLog || []).join('\\n')") or "").splitlines()
            if s.startswith("page ")][-1]
    height = int(page.split()[1].split("x")[1])
    # Below the page: the Controls panel scrolled down with real wheel
    # notches (towards the user: Emscripten's GLFW hands ImGui the DOM
    # deltaY with its sign reversed, zoom_and_readout) until it is in view.
    for _ in range(10):
        if by <= height - 12:
            break
        browser.call("Input.dispatchMouseEvent", type="mouseMoved", x=20, y=height // 2)
        time.sleep(0.3)
        browser.call("Input.dispatchMouseEvent", type="mouseWheel", x=20, y=height // 2, deltaX=0,
                     deltaY=-100)
        time.sleep(0.5)
        bx, by, after = button()
    print("       Export PNG at %d %d" % (bx, by))
    name = "explorer-step00000-macro-1600x1200.png"
    click(browser, bx, by)
    wait_for(lambda s: s == "export panel macro %s 1600x1200 ok (download)" % name,
             "the export of the macro view (Export PNG at %d %d)" % (bx, by), after)
    data = downloaded(folder, name, failures)
    if data is None:
        return
    w, h, rows = png_rgb(data)
    frac = sum(1 for row in rows for p in row if max(p) - min(p) > 40) / (w * h)
    print("       download %s: %dx%d, %.1f %% colour-map pixels" % (name, w, h, 100 * frac))
    if (w, h) != (1600, 1200):
        failures.append("the downloaded PNG is %dx%d, not 1600x1200" % (w, h))
    if frac < 0.20:
        failures.append("the downloaded macro view shows no mesh (%.1f %% colour-map pixels)" % (100 * frac))


def explore_bundled(browser, a, wait_for, failures):
    """Checks 4-6 on the page that opens the bundled run folder."""
    browser.open(a.bundled)
    wait_for(lambda s: s == "ready scene=femxdem-tiny gauss=32", "the bundled run to open")
    wait_for(lambda s: s == "snapshot step 3 eps11 %.4f" % (300 * LOAD_STEP), "the bundled run's last step")
    at3 = wait_for(lambda s: s.startswith("ve panel step 3 point %d dem step " % POINT),
                   "point %d's VE at step 3 (replayed)" % POINT)
    wait_for(lambda s: s.startswith("timeline slider at "), "the timeline slider")
    time.sleep(1)  # the layout settled: the slider where it was logged last
    slider = [s for s in (browser.evaluate("(window.femxdemLog || []).join('\\n')") or "").splitlines()
              if s.startswith("timeline slider at ")][-1]
    print("       %s" % slider)
    x0, x1, y = (int(v) for v in slider.split()[3:6])
    # A real drag: pressed near the right end (the last step), moved to the left end.
    browser.call("Input.dispatchMouseEvent", type="mouseMoved", x=x1 - 4, y=y)
    time.sleep(0.5)
    browser.call("Input.dispatchMouseEvent", type="mousePressed", x=x1 - 4, y=y, button="left",
                 buttons=1, clickCount=1)
    time.sleep(0.3)
    for k in range(1, 11):
        xx = x1 - 4 - (x1 - x0) * k // 10
        browser.call("Input.dispatchMouseEvent", type="mouseMoved", x=max(x0, xx), y=y, button="left", buttons=1)
        time.sleep(0.1)
    time.sleep(0.3)
    browser.call("Input.dispatchMouseEvent", type="mouseReleased", x=x0, y=y, button="left", clickCount=1)
    try:
        wait_for(lambda s: s == "timeline step 0 eps11 0.0000", "the timeline dragged back to step 0")
    finally:
        shot = base64.b64decode(browser.call("Page.captureScreenshot", format="png")["data"])
        with open(os.path.join(a.out, "explorer-web-drag.png"), "wb") as f:
            f.write(shot)
    at0 = wait_for(lambda s: s.startswith("ve panel step 0 point %d dem step " % POINT),
                   "point %d's VE at step 0" % POINT)
    if at0.split()[8] == at3.split()[8]:
        failures.append("the VE view did not change with the timeline: '%s' / '%s'" % (at3, at0))
    gp = wait_for(lambda s: s.startswith("gp 20 at "), "gauss point 20's position")
    click(browser, *(int(v) for v in gp.split()[3:5]))
    wait_for(lambda s: s == "select element 6 gp 1 point 20", "the click to select point 20")
    wait_for(lambda s: s.startswith("ve panel step 0 point 20 dem step "), "point 20's VE at step 0")
    zoom_and_readout(browser, wait_for, failures)
    export_download(browser, a, wait_for, failures)
    time.sleep(0.5)
    shot = base64.b64decode(browser.call("Page.captureScreenshot", format="png")["data"])
    path = os.path.join(a.out, "explorer-web-open.png")
    with open(path, "wb") as f:
        f.write(shot)
    print("screenshot %s" % path)
    exports_download(browser, a, wait_for, failures)


def explore_regularised(browser, url, wait_for, failures):
    """Check 10: the page opens a regularised run folder (the second gradient):
    its double-stress and gradient-gap fields are offered, and the selected
    point's VE is replayed at the last step."""
    browser.open(url)
    wait_for(lambda s: s == "ready scene=femxdem-tiny gauss=32", "the regularised run to open")
    wait_for(lambda s: s == "snapshot step 3 eps11 %.4f" % (300 * LOAD_STEP),
             "the regularised run's last step")
    wait_for(lambda s: s.startswith("ve panel step 3 point %d dem step " % POINT),
             "point %d's VE at step 3 of the regularised run (replayed)" % POINT)
    for name in ("double stress D|grad v| [N/m]", "|v - grad u| [%] (0 in element means)"):
        line = wait_for(lambda s, n=name: s.startswith("field ") and s.endswith(" " + n),
                        "the field '%s' offered" % name)
        print("       %s" % line)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("url")
    ap.add_argument("out")
    ap.add_argument("--chromium", default=shutil.which("chromium") or "chromium")
    ap.add_argument("--timeout", type=float, default=120)
    ap.add_argument("--size", default="1280x800")
    ap.add_argument("--bundled", help="the page on the bundled run folder (checks 4-9)")
    ap.add_argument("--bundled-run", help="that run folder on disk (check 9 reads its macro.csv)")
    ap.add_argument("--bundled-sg", help="the page on the bundled regularised run folder (check 10)")
    a = ap.parse_args()
    width, height = (int(v) for v in a.size.split("x"))
    os.makedirs(a.out, exist_ok=True)
    profile = tempfile.mkdtemp(prefix="femxdem-chromium-")
    browser = Chromium(a.chromium, profile, os.path.join(a.out, "chromium.log"), width, height)
    failures = []
    t0 = time.time()

    def log():
        return browser.evaluate("(window.femxdemLog || []).join('\\n')") or ""

    def wait_for(pred, what, after=0):
        """The first log line from index `after` on that satisfies pred."""
        while time.time() - t0 < a.timeout:
            text = log()
            hit = [line for line in text.splitlines()[after:] if pred(line)]
            if hit:
                print("%5.1f s  %s" % (time.time() - t0, hit[0]))
                return hit[0]
            if any(line.startswith("error: ") for line in text.splitlines()):
                break
            time.sleep(0.2)
        raise RuntimeError("no %s (page error or timeout); page log:\n%s" % (what, log()))

    try:
        browser.open(a.url)
        wait_for(lambda s: s == "ready scene=femxdem-tiny gauss=32", "the run to start")
        expect = "snapshot step 1 eps11 %.4f" % (100 * LOAD_STEP)
        wait_for(lambda s: s == expect, "'%s'" % expect)
        # The engine has its own thread (a worker): the page was isolated
        # (SharedArrayBuffer) and kept drawing while step 1 computed.
        if browser.evaluate("self.crossOriginIsolated") is not True:
            failures.append("the page is not cross-origin isolated (COOP/COEP headers missing)")
        frames = 0
        for k in range(1, STEPS + 1):
            line = wait_for(lambda s: s.startswith("frames drawn while step %d computed: " % k),
                            "the frame count of step %d" % k)
            frames += int(line.split()[-1])
        if frames < MIN_FRAMES_DURING_STEPS:
            failures.append("the page drew %d frames while steps 1-%d computed (want >= %d): the "
                            "engine blocks the page" % (frames, STEPS, MIN_FRAMES_DURING_STEPS))
        view = wait_for(lambda s: s.startswith("macro view "), "the macro view layout")
        vx, vy, vw, vh = (int(v) for v in view.split()[2:6])
        gp = wait_for(lambda s: s.startswith("gp %d at " % POINT), "gauss point %d's position" % POINT)
        x, y = (int(v) for v in gp.split()[3:5])
        # ImGui needs to see the pointer over the view for a frame before the press.
        browser.call("Input.dispatchMouseEvent", type="mouseMoved", x=x, y=y)
        time.sleep(0.5)
        browser.call("Input.dispatchMouseEvent", type="mousePressed", x=x, y=y, button="left", clickCount=1)
        time.sleep(0.2)
        browser.call("Input.dispatchMouseEvent", type="mouseReleased", x=x, y=y, button="left", clickCount=1)
        wait_for(lambda s: s == "select element 3 gp 2 point %d" % POINT, "the click to select point %d" % POINT)
        wait_for(lambda s: s.startswith("ve panel point %d element 3 gp 2 discs 60 contacts " % POINT),
                 "the VE panel of point %d" % POINT)
        time.sleep(0.5)  # a frame or two with the VE drawn
        shot = base64.b64decode(browser.call("Page.captureScreenshot", format="png")["data"])
        path = os.path.join(a.out, "explorer-web.png")
        with open(path, "wb") as f:
            f.write(shot)
        w, h, rows = png_rgb(shot)
        print("screenshot %s (%dx%d)" % (path, w, h))

        def saturated(p):
            return max(p) - min(p) > 40

        macro = [rows[yy][xx] for yy in range(vy, min(h, vy + vh)) for xx in range(vx, min(w, vx + vw))]
        frac = sum(map(saturated, macro)) / max(1, len(macro))
        print("macro view: %.1f %% colour-map pixels" % (100 * frac))
        if frac < 0.20:
            failures.append("the macro view shows no mesh (%.1f %% colour-map pixels, want >= 20 %%)" % (100 * frac))
        right = vx + vw
        ve = [rows[yy][xx] for yy in range(0, int(0.55 * h)) for xx in range(right, w)]
        chains = sum(1 for r, g, b in ve if (r > 170 and g < 90 and b < 90) or (b > 170 and r < 90) or
                     (g > 130 and r < 80 and b < 110))
        print("VE view: %d force-chain pixels" % chains)
        if chains < 50:
            failures.append("the VE view shows no force chains (%d red/blue/green pixels)" % chains)
        colours = len({p for row in rows for p in row[::4]})
        if colours < 50:
            failures.append("the page looks blank (%d colours)" % colours)
        # The Controls panel's rows of widgets within its width (widget_rows.hpp), as on the desktop.
        controls = [s for s in page_log(browser) if s.startswith("view text controls ")]
        print("%s" % (controls[-1] if controls else "no Controls text check"))
        if not controls or not controls[-1].split(": ", 1)[1].split(" (")[0].endswith(
                "strings, 0 cut, 0 outside, 0 overlapping"):
            failures.append("the Controls panel's widgets are not all legible: %s" %
                            (controls[-1] if controls else "no 'view text controls' line"))
        if a.bundled:
            explore_bundled(browser, a, wait_for, failures)
        if a.bundled_sg:
            explore_regularised(browser, a.bundled_sg, wait_for, failures)
    except Exception as e:  # noqa: BLE001 - any failure is a test failure, reported
        failures.append(str(e))
    finally:
        browser.close()
        shutil.rmtree(profile, ignore_errors=True)
    for f in failures:
        print("FAIL: " + f, file=sys.stderr)
    print("web_check: %s in %.1f s" % ("FAILED" if failures else "passed", time.time() - t0))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
