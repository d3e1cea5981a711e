#!/usr/bin/env python3
"""`shadowplay serve` end to end (issue 17), in headless Chromium driven over the DevTools
protocol on a pipe (--remote-debugging-pipe: NUL-separated JSON on fds 3 and 4).

Serves a copy of a small scene on a free port, loads the page, checks that it shows the film and
logs no console error, edits the scene (twice in a row, so the first rebuild is cancelled) and
sees /status.json count a new build and the page follow without a reload, breaks the scene and
sees the located error on the page while the last good film is still served, checks that paths
out of the output folder get 404 and that the server listens on loopback only, and stops it
with Ctrl-C. Usage: serve_browser_test.py path/to/shadowplay (run from the repository root)."""
import http.client, json, os, re, shutil, signal, socket, subprocess, sys, tempfile, time

binary = os.path.abspath(sys.argv[1])
root = os.getcwd()
work = tempfile.mkdtemp(prefix="serve-test-")
failures = []


def check(ok, what):
    print(("ok   " if ok else "FAIL ") + what, flush=True)
    if not ok:
        failures.append(what)


def wait_for(predicate, seconds, what):
    end = time.time() + seconds
    while time.time() < end:
        value = predicate()
        if value:
            return value
        time.sleep(0.1)
    check(False, "timed out after %d s waiting for %s" % (seconds, what))
    return None


# The scene, with its puppet and sounds named by absolute paths so that the copy builds.
scene = os.path.join(work, "small.yaml")
text = open("tests/crash/small.yaml").read()
text = text.replace("../../puppets/", root + "/puppets/").replace("../../scenes/", root + "/scenes/")
open(scene, "w").write(text)

with socket.socket() as s:
    s.bind(("127.0.0.1", 0))
    port = s.getsockname()[1]
server = subprocess.Popen([binary, "serve", scene, "--port", str(port), "--out", os.path.join(work, "out"), "-j", "2"],
                          stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)


def get(path):
    c = http.client.HTTPConnection("127.0.0.1", port, timeout=10)
    try:
        c.request("GET", path)
        r = c.getresponse()
        return r.status, r.read()
    except OSError:
        return None, b""
    finally:
        c.close()


def status():
    code, body = get("/status.json")
    return json.loads(body) if code == 200 else None


def save(new_text):  # as an editor does: a new file renamed over the old
    with open(scene + ".swp", "w") as f:
        f.write(new_text)
    os.rename(scene + ".swp", scene)


class Chromium:
    def __init__(self):
        self.to_r, self.to_w = os.pipe()
        self.from_r, self.from_w = os.pipe()
        profile = os.path.join(work, "profile")
        self.proc = subprocess.Popen(
            ["chromium", "--headless", "--no-sandbox", "--disable-gpu", "--no-first-run", "--mute-audio",
             "--remote-debugging-pipe", "--user-data-dir=" + profile, "about:blank"],
            pass_fds=(3, 4), stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
            preexec_fn=self.give_pipes)
        os.close(self.to_r)
        os.close(self.from_w)
        self.buffer = b""
        self.next_id = 0
        self.events = []
        self.session = None

    def give_pipes(self):  # in the child: the pipe ends on fds 3 (commands in) and 4 (replies out)
        reader, writer = os.dup(self.to_r), os.dup(self.from_w)
        os.dup2(reader, 3)
        os.dup2(writer, 4)

    def send(self, method, params=None, session=True):
        self.next_id += 1
        message = {"id": self.next_id, "method": method, "params": params or {}}
        if session and self.session:
            message["sessionId"] = self.session
        os.write(self.to_w, json.dumps(message).encode() + b"\0")
        while True:
            reply = self.receive()
            if reply.get("id") == self.next_id:
                if "error" in reply:
                    raise RuntimeError(method + ": " + json.dumps(reply["error"]))
                return reply.get("result", {})
            self.events.append(reply)

    def receive(self):
        while b"\0" not in self.buffer:
            chunk = os.read(self.from_r, 65536)
            if not chunk:
                raise RuntimeError("chromium closed the pipe")
            self.buffer += chunk
        message, self.buffer = self.buffer.split(b"\0", 1)
        return json.loads(message)

    def open(self, url):
        target = self.send("Target.createTarget", {"url": "about:blank"}, session=False)["targetId"]
        self.session = self.send("Target.attachToTarget", {"targetId": target, "flatten": True}, session=False)["sessionId"]
        self.send("Runtime.enable")
        self.send("Log.enable")
        self.send("Page.enable")
        self.send("Page.navigate", {"url": url})

    def eval(self, expression):
        result = self.send("Runtime.evaluate", {"expression": expression, "returnByValue": True})
        return result.get("result", {}).get("value")

    def console_errors(self):
        errors = []
        for e in self.events:
            p = e.get("params", {})
            if e.get("method") == "Runtime.exceptionThrown":
                errors.append(json.dumps(p.get("exceptionDetails", {}))[:300])
            elif e.get("method") == "Runtime.consoleAPICalled" and p.get("type") == "error":
                errors.append(json.dumps(p.get("args", []))[:300])
            elif e.get("method") == "Log.entryAdded" and p.get("entry", {}).get("level") == "error":
                errors.append(p["entry"].get("text", "")[:300])
        return errors

    def close(self):
        self.proc.kill()
        self.proc.wait()


browser = None
try:
    first = wait_for(lambda: (status() or {}).get("builds", 0) >= 1 and status(), 240, "the first build")
    check(bool(first) and first["ok"], "the first build is ok: %s" % (first or {}).get("error"))
    code, film1 = get("/files/preview.mp4")
    check(code == 200 and len(film1) > 1000, "the preview film is served (%s, %d bytes)" % (code, len(film1)))

    browser = Chromium()
    browser.open("http://127.0.0.1:%d/" % port)
    wait_for(lambda: browser.eval("document.body.dataset.builds") == "1", 30, "the page to show build 1")
    check(bool(wait_for(lambda: browser.eval("!!document.querySelector('video#preview') && "
                                             "document.querySelector('video#preview').src.includes('/files/preview.mp4')"),
                        30, "the preview video")), "the page has the preview video element")
    wait_for(lambda: browser.eval("document.querySelectorAll('#config button.copy').length") == 1, 30,
             "the configuration of the frame under the cursor")
    yaml_line = browser.eval("document.querySelector('#config button.copy').dataset.yaml")
    check(bool(yaml_line) and re.match(r"^- \{t: 0, x: [0-9.]+, y: [0-9.]+, theta: .*j10: ", yaml_line or ""),
          "'copy as key frame' holds a key frame line: %s" % yaml_line)
    browser.eval("window.notReloaded = true; document.getElementById('scrub').value = 10;"
                 "document.getElementById('scrub').dispatchEvent(new Event('input'))")
    check(browser.eval("document.getElementById('frameNo').textContent") == "11", "scrubbing shows frame 11")

    if os.environ.get("SERVE_TEST_SCREENSHOT"):  # to look at the page: a PNG of it at build 1
        import base64
        browser.send("Emulation.setDeviceMetricsOverride", {"width": 1400, "height": 1000, "deviceScaleFactor": 1,
                                                             "mobile": False})
        time.sleep(1)
        shot = browser.send("Page.captureScreenshot", {"format": "png"})["data"]
        open(os.environ["SERVE_TEST_SCREENSHOT"], "wb").write(base64.b64decode(shot))

    # Two saves in a row: the build of the first is cancelled by the second.
    builds = first["builds"]
    save(text.replace("x: 2.7", "x: 2.6"))
    wait_for(lambda: (status() or {}).get("building"), 30, "the rebuild to start")
    time.sleep(0.5)
    edited = text.replace("x: 2.7", "x: 2.5")
    save(edited)
    second = wait_for(lambda: (status() or {}).get("builds", 0) > builds and status(), 240, "the rebuild")
    check(bool(second) and second["builds"] == builds + 1 and second["ok"],
          "/status.json counts one new build for the two saves, ok (%s)" % (second or {}).get("builds"))
    wait_for(lambda: browser.eval("document.body.dataset.builds") == str(builds + 1), 30, "the page to follow")
    check(browser.eval("window.notReloaded === true"), "the page followed the build without a reload")
    code, motion = get("/files/scene.json")
    check(code == 200 and '"x": 2.5' in motion.decode(), "the film was built from the second save")

    # A broken save: the error with its location, and the last good film still served.
    code, film2 = get("/files/preview.mp4")
    save(edited.replace("keyframes:", "keyframe:", 1))
    third = wait_for(lambda: (status() or {}).get("builds", 0) > builds + 1 and status(), 120, "the broken build")
    located = re.search(r"small\.yaml:\d+:\d+: error: .*keyframe", (third or {}).get("error", ""))
    check(bool(third) and not third["ok"] and bool(located), "/status.json has the located error: %r" % (third or {}).get("error"))
    check(third is not None and "^" in third.get("error", ""), "the error has its line and caret")
    wait_for(lambda: "keyframe" in (browser.eval("document.getElementById('error').textContent") or ""), 30,
             "the page to show the error")
    check("failed" in browser.eval("document.getElementById('status').className"), "the page says the build failed")
    code, film3 = get("/files/preview.mp4")
    check(code == 200 and film3 == film2, "the last good film is still served")
    errors = browser.console_errors()
    check(not errors, "no console error in the page: %s" % errors)

    # Only what it built, and only to this machine.
    for path in ["/files/../../etc/passwd", "/files/%2e%2e/%2e%2e/etc/passwd", "/files//etc/passwd", "/etc/passwd",
                 "/files/frames"]:
        check(get(path)[0] == 404, "%s gets 404" % path)
    os.symlink("/etc", os.path.join(work, "out", "small", "etc"))
    check(get("/files/etc/passwd")[0] == 404, "a symlink out of the output folder gets 404")
    listening = [l.split() for l in open("/proc/net/tcp").read().splitlines()[1:]]
    mine = [l[1] for l in listening if l[3] == "0A" and int(l[1].split(":")[1], 16) == port]
    check(mine == ["0100007F:%04X" % port], "the server listens on 127.0.0.1 only: %s" % mine)
    addresses = [a for a in subprocess.run(["hostname", "-I"], capture_output=True, text=True).stdout.split()
                 if not a.startswith("127.") and ":" not in a]
    for address in addresses[:1]:
        with socket.socket() as s:
            s.settimeout(3)
            refused = s.connect_ex((address, port)) != 0
        check(refused, "a connection to %s:%d is refused" % (address, port))

    # Ctrl-C stops it as it stops a build.
    server.send_signal(signal.SIGINT)
    try:
        code = server.wait(timeout=20)
    except subprocess.TimeoutExpired:
        code = None
    check(code == 130, "Ctrl-C stops the server with exit code 130 (got %s)" % code)
    temps = [os.path.join(d, f) for d, _, fs in os.walk(os.path.join(work, "out")) for f in fs if ".tmp." in f]
    check(not temps, "no temp files left: %s" % temps)
finally:
    if browser:
        browser.close()
    if server.poll() is None:
        server.kill()
    out, err = server.communicate()
    if failures:
        print("--- serve stdout ---\n" + out + "\n--- serve stderr (last 2000 chars) ---\n" + err[-2000:])
    shutil.rmtree(work, ignore_errors=True)

print("%d failed" % len(failures))
sys.exit(1 if failures else 0)
