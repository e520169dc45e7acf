"""How soon the page of mv-tune shows a new valve once the answer comes.

usage: tune_page.py URL REPS N.  Drives headless Chromium over the DevTools
protocol (a minimal WebSocket client: the standard library has none):
loads the page, clicks its own +5% / -5% buttons of alpha_ant in turn and
reads, after each, the page's body data-drawn: the seconds from the
answer's arrival to the new valve drawn (the page's work: the JSON read,
the drawing updated, rendered) and to the next frame after it (on screen),
in real time (no virtual time budget).  Prints "N median max" of each.  WebGL is
SwiftShader's, on the CPU."""
import base64
import json
import os
import shutil
import socket
import struct
import subprocess
import sys
import tempfile
import time
import urllib.parse
import urllib.request


class Socket:
    def __init__(self, url):
        u = urllib.parse.urlparse(url)
        self.s = socket.create_connection((u.hostname, u.port), timeout=60)
        key = base64.b64encode(os.urandom(16)).decode()
        self.s.sendall(('GET %s HTTP/1.1\r\nHost: %s\r\nUpgrade: websocket\r\nConnection: Upgrade\r\n'
                        'Sec-WebSocket-Key: %s\r\nSec-WebSocket-Version: 13\r\n\r\n' % (u.path, u.netloc, key)).encode())
        head = b''
        while b'\r\n\r\n' not in head:
            head += self.s.recv(1)
        if b' 101 ' not in head.split(b'\r\n')[0]:
            sys.exit('tune_page: no WebSocket: %r' % head[:80])
        self.id = 0

    def exact(self, n):
        b = b''
        while len(b) < n:
            chunk = self.s.recv(n - len(b))
            if not chunk:
                sys.exit('tune_page: the browser closed the connection')
            b += chunk
        return b

    def send(self, obj):
        data, mask = json.dumps(obj).encode(), os.urandom(4)
        n = len(data)
        head = bytes([0x81]) + (bytes([0x80 | n]) if n < 126 else bytes([0xFE]) + struct.pack('>H', n))
        self.s.sendall(head + mask + bytes(b ^ mask[i % 4] for i, b in enumerate(data)))

    def recv(self):
        msg = b''
        while True:
            b0, b1 = self.exact(2)
            n = b1 & 0x7F
            if n == 126:
                n = struct.unpack('>H', self.exact(2))[0]
            elif n == 127:
                n = struct.unpack('>Q', self.exact(8))[0]
            msg += self.exact(n)
            if b0 & 0x80:
                return json.loads(msg)

    def call(self, method, **params):
        self.id += 1
        self.send({'id': self.id, 'method': method, 'params': params})
        while True:
            m = self.recv()
            if m.get('id') == self.id:
                return m.get('result', {})

    def js(self, expr):
        return self.call('Runtime.evaluate', expression=expr, returnByValue=True).get('result', {}).get('value')


def wait(ws, expr, want, limit=60, fatal=True):
    t0 = time.time()
    while time.time() - t0 < limit:
        v = ws.js(expr)
        if (v if want is None else v == want):
            return v
        time.sleep(0.02)
    if fatal:
        sys.exit('tune_page: %s never became %r' % (expr, want))
    return None


def main():
    url, reps, N = sys.argv[1], int(sys.argv[2]), sys.argv[3]
    prof = tempfile.mkdtemp()
    browser = subprocess.Popen(['chromium', '--headless=new', '--no-sandbox', '--no-first-run', '--disable-dev-shm-usage',
                                '--user-data-dir=' + prof,
                                '--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--window-size=1000,700',
                                '--remote-debugging-port=0', 'about:blank'],
                               stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    try:
        port_file = os.path.join(prof, 'DevToolsActivePort')
        for _ in range(300):
            if os.path.exists(port_file) and open(port_file).read().strip():
                break
            time.sleep(0.1)
        port = open(port_file).read().split()[0]
        pages = json.load(urllib.request.urlopen('http://127.0.0.1:%s/json/list' % port))
        ws = Socket(next(p for p in pages if p['type'] == 'page')['webSocketDebuggerUrl'])
        for tries in range(3):   # a first load that never draws is tried again
            ws.call('Page.navigate', url=url)
            if wait(ws, 'document.body && document.body.dataset.drawn', None, 30, tries == 2):
                break
        rev = int(ws.js('document.body.dataset.rev'))
        times, built = [], []
        for r in range(2 * reps):
            ws.js("document.getElementById('step-alpha_ant-%s').click()" % ('up' if r % 2 == 0 else 'down'))
            rev += 1
            drawn = wait(ws, "(document.body.dataset.drawn || '').split(' ')[0]", str(rev))
            f = ws.js('document.body.dataset.drawn').split()
            times.append(float(f[1]))
            built.append(float(f[2]))
            del drawn
        times.sort()
        built.sort()
        print('%5s %-24s %8.4f %8.4f %8.4f %8.4f' % (N, 'alpha_ant +5%, -5%', built[len(built) // 2], built[-1],
                                                  times[len(times) // 2], times[-1]))
    finally:
        browser.terminate()
        browser.wait()
        shutil.rmtree(prof, ignore_errors=True)


main()
