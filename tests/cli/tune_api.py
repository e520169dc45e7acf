"""The HTTP API of mv-tune (see mv-tune(1)), against a running server.

usage: tune_api.py URL STARTDIR.  Prints "ok - ..." / "FAIL - ..." lines.
Every bad request must get its 4xx and leave the design as it was."""
import http.client
import json
import os
import re
import socket
import sys
import threading
import time
import urllib.parse

URL, START = sys.argv[1], sys.argv[2]
HOST = urllib.parse.urlparse(URL).netloc
H, P = HOST.split(':')


def check(name, cond):
    print(('ok - ' if cond else 'FAIL - ') + name, flush=True)


def request(method, path, body=None, headers=None, chunks=None):
    c = http.client.HTTPConnection(H, int(P), timeout=30)
    hd = {'Host': HOST}
    hd.update(headers or {})
    if body is not None and 'Content-Type' not in hd:
        hd['Content-Type'] = 'application/x-www-form-urlencoded'
    try:
        if chunks is not None:
            c.request(method, path, body=iter(chunks), headers=hd, encode_chunked=True)
        else:
            c.request(method, path, body=body, headers=hd)
        r = c.getresponse()
        data = r.read()
    except (ConnectionError, http.client.HTTPException) as e:
        return 0, {'error': str(e)}, b''
    finally:
        c.close()
    try:
        j = json.loads(data)
    except ValueError:
        j = None
    return r.status, j, data


def state():
    return request('GET', '/api/state')[1]['state']


def param(st, key):
    return next(p['v'] for p in st['params'] if p['key'] == key)


def pages():
    s, _, d = request('GET', '/')
    check('GET / is the page (it loads tune.js and three.js)', s == 200 and b'tune.js' in d and b'three.min.js' in d)
    s, _, d = request('GET', '/three.min.js')
    check('three.js is served from libjs-three (%d bytes)' % len(d), s == 200 and len(d) > 100000 and b'WebGLRenderer' in d)
    s, _, d = request('GET', '/OrbitControls.js')
    check('OrbitControls is served', s == 200 and b'OrbitControls' in d)
    for path in ['/nope', '/../../etc/passwd', '/three.min.js/../../../etc/passwd', '/api/', '/data/params/default.txt']:
        s, j, _ = request('GET', path)
        check('GET %s: 404 with a reason' % path, s == 404 and j and 'no such page' in j['error'])


def first_state():
    st = state()
    check('state: rev 0, N 32, 100 mmHg, every coefficient (%d)' % len(st['params']),
          st['rev'] == 0 and st['N'] == 32 and abs(st['pressure'] - 100) < 1e-9 and len(st['params']) >= 30)
    check('state: the first solve started from the mesh', not st['solve']['warm'] and st['solve']['changed'] == 'start')
    j = st['judge']
    check('judge: free edges (%s), intersections (%d), ring, 6 papillary roots' % (j['edge'], j['intersections']),
          j['edge'] == [16, 16] and j['intersections'] >= 0 and len(j['roots']) == 6 and j['ring'][1] > 9)
    check('judge: tension extremes per region', any(t['region'] == 'ant_circ' and 0 < t['min'] < t['max'] for t in j['tension']))
    s, j, _ = request('GET', '/api/valve')
    v = j['valve']
    check('valve: %d vertices, %d links, a tension per link' % (len(v['j']), len(v['a'])),
          s == 200 and len(v['x']) == 3 * len(v['j']) and len(v['tension']) == len(v['a']) and 'ring' in v['vregions'])
    return st


def change(st0):
    alpha = 1.8375   # +5 %
    s, j, _ = request('POST', '/api/set', 'rev=0&alpha_ant=%.17g' % alpha)
    st = j['state'] if s == 200 else {}
    check('alpha_ant +5%: 200, rev 1, the new value', s == 200 and st['rev'] == 1 and abs(param(st, 'alpha_ant')[0] - alpha) < 1e-8)
    sv = st.get('solve', {})
    check('warm: %s Newton steps (cold %d), |F| %s, %s s' % (sv.get('iterations'), st0['solve']['iterations'],
                                                          sv.get('residual'), sv.get('seconds')),
          sv.get('warm') and sv['iterations'] < st0['solve']['iterations'] and sv['residual'] < 1e-3)
    check('the change is named: %s' % sv.get('changed'), 'alpha_ant' in sv.get('changed', ''))
    check('the answer carries the new valve', s == 200 and len(j['valve']['x']) > 0)
    s, j, _ = request('POST', '/api/set', 'rev=1&alpha_ant=%.17g' % alpha)
    check('the same value again: 200, nothing solved, rev stays 1', s == 200 and j['state']['rev'] == 1)
    return state()


BAD = [
    ('a non-number', 'POST', '/api/set', 'alpha_ant=abc', {}, 400, 'not a number'),
    ('an unknown key', 'POST', '/api/set', 'alpha_antt=1', {}, 400, 'unknown key'),
    ('a field without =', 'POST', '/api/set', 'alpha_ant', {}, 400, 'expected key=value'),
    ('an empty body', 'POST', '/api/set', '', {}, 400, 'nothing to change'),
    ('a key twice', 'POST', '/api/set', 'alpha_ant=1&alpha_ant=2', {}, 400, 'twice'),
    ('root1 with one value', 'POST', '/api/set', 'root1=1', {}, 400, 'takes 3 values'),
    ('N not an integer', 'POST', '/api/set', 'N=6.4e1x', {}, 400, "N '6.4e1x': expected a whole number"),
    ('a negative coefficient', 'POST', '/api/set', 'alpha_ant=-1', {}, 422, 'expected a number in'),
    ('infinity', 'POST', '/api/set', 'alpha_ant=inf', {}, 400, 'not a number'),
    ('N 48', 'POST', '/api/set', 'N=48', {}, 422, 'power of two'),
    ('N 1024', 'POST', '/api/set', 'N=1024', {}, 422, 'power of two'),
    ('pressure 1e9 mmHg', 'POST', '/api/set', 'pressure=1e9', {}, 422, 'at most 1000 mmHg'),
    ('a stale revision', 'POST', '/api/set', 'rev=0&alpha_ant=1.5', {}, 409, 'changed since revision'),
    ('rev not a number', 'POST', '/api/set', 'rev=x&alpha_ant=1.5', {}, 400, "rev 'x': expected a whole number"),
    ('a solve that fails', 'POST', '/api/set', 'ell=1e-9', {}, 422, 'no solution'),
    ('a huge body (declared)', 'POST', '/api/set', 'alpha_ant=1&x=' + 'y' * 100000, {}, 413, 'over 4096 bytes'),
    ('another site\'s page', 'POST', '/api/set', 'alpha_ant=1.5', {'Origin': 'http://evil.example'}, 403, 'Origin'),
    ('another Host (DNS rebinding)', 'GET', '/api/state', None, {'Host': 'evil.example:80'}, 403, 'Host'),
    ('GET on a POST path', 'GET', '/api/set', None, {}, 405, 'POST only'),
    ('POST on a GET path', 'POST', '/api/state', 'a=1', {}, 405, 'GET only'),
    ('PUT', 'PUT', '/api/set', 'alpha_ant=1', {}, 405, 'POST only'),
    ('undo with a stranger key', 'POST', '/api/undo', 'x=1', {}, 400, 'only rev'),
    ('a redo with nothing to redo', 'POST', '/api/redo', '', {}, 409, 'nothing to redo'),
    # %00 ended the C string: read as alpha_ant=1.9 and as the key alpha_ant
    ('a NUL in a value', 'POST', '/api/set', 'alpha_ant=1.9%00xyz', {}, 400, 'NUL byte'),
    ('a NUL in a key', 'POST', '/api/set', 'alpha_ant%00x=1.9', {}, 400, 'NUL byte'),
]


def bad(st):
    for name, method, path, body, hd, want, why in BAD:
        s, j, _ = request(method, path, body, hd)
        err = (j or {}).get('error', '')
        check('%s: %d (got %d: %s)' % (name, want, s, err[:90]), s == want and why in err)
    s, j, _ = request('POST', '/api/set', chunks=[b'alpha_ant=1&x='] + [b'y' * 1000] * 10)
    check('a huge body (chunked): 413 (got %d)' % s, s == 413)
    now = state()
    check('after all the bad requests: rev %d, alpha_ant %s, unchanged' % (now['rev'], param(now, 'alpha_ant')),
          now['rev'] == st['rev'] and now['params'] == st['params'] and now['N'] == st['N'])


def raw(text):
    """The status code of a request written by hand (no Host header)."""
    with socket.create_connection((H, int(P)), timeout=30) as c:
        c.sendall(text.encode())
        head = c.recv(4096).decode('latin-1')
    m = re.match(r'HTTP/1\.[01] (\d+)', head)
    return int(m.group(1)) if m else 0, head


def no_host():
    s, head = raw('GET /api/state HTTP/1.0\r\n\r\n')
    check('a request without Host: 403 (got %d), naming it' % s, s == 403 and 'no Host header' in head)


def idle():
    """40 connections that send nothing, then a normal request: answered at
    once (16 threads and a 10 s timeout held it back 15 s)."""
    socks = [socket.create_connection((H, int(P)), timeout=30) for _ in range(40)]
    t0 = time.time()
    s, j, _ = request('GET', '/api/state')
    dt = time.time() - t0
    for c in socks:
        c.close()
    check('40 idle connections: a request answered in %.2f s (< 2 s)' % dt, s == 200 and dt < 2)
    socks = [socket.create_connection((H, int(P)), timeout=30)]
    time.sleep(4)
    closed = socks[0].recv(10) == b''
    socks[0].close()
    check('an idle connection is closed after 3 s', closed)


def collapse(st):
    """alpha_ant 1e6 is in range and solves to a collapsed valve: said."""
    s, j, _ = request('POST', '/api/set', 'rev=%d&alpha_ant=1e6' % st['rev'])
    jd = (j or {}).get('state', {}).get('judge', {})
    check('alpha_ant 1e6: 200 and %s links far shorter than their law\'s length (shortest %s)' %
          (jd.get('collapsed'), jd.get('shortest')), s == 200 and jd.get('collapsed', 0) > 0 and jd['shortest'] < 0.1)
    check('the paper\'s valve: no such link (shortest %s)' % st['judge']['shortest'],
          st['judge']['collapsed'] == 0 and st['judge']['shortest'] > 0.1)
    s, j, _ = request('POST', '/api/undo', '')
    check('undo of alpha_ant 1e6 names its step: %s' % (j or {}).get('state', {}).get('solve', {}).get('changed'),
          s == 200 and j['state']['solve']['changed'] == 'alpha_ant[1] 1000000 -> 1.8375' and
          j['state']['solve']['stages'] == 0)
    return j['state']


def concurrent(st):
    """A slow change (N 32 -> 128) and, while it is solved, five more from
    other clients at the old revision: each gets 409, none changes the
    design, the slow one lands."""
    out = {}

    def slow():
        out['slow'] = request('POST', '/api/set', 'rev=%d&N=128' % st['rev'])[0]

    t = threading.Thread(target=slow)
    t.start()
    codes = []
    for _ in range(5):
        time.sleep(0.05)
        codes.append(request('POST', '/api/set', 'rev=%d&alpha_post=1.2' % st['rev'])[0])
    t.join()
    now = state()
    check('concurrent clients: %s all 409' % codes, codes == [409] * 5)
    check('the slow change landed (%s): N %d, alpha_post %s' % (out.get('slow'), now['N'], param(now, 'alpha_post')),
          out.get('slow') == 200 and now['N'] == 128 and param(now, 'alpha_post') == param(st, 'alpha_post'))
    return now


def history(st):
    s, j, _ = request('POST', '/api/undo', 'rev=%d' % st['rev'])
    check('undo: back to N 32', s == 200 and j['state']['N'] == 32 and j['state']['redo'] == 1)
    check('undo: the status names the undone step (%s)' % j['state']['solve']['changed'],
          j['state']['solve']['changed'] == 'N 128 -> 32')
    s, j, _ = request('POST', '/api/redo', '')
    check('redo: N 128 again', s == 200 and j['state']['N'] == 128)
    check('redo: the status names the step (%s)' % j['state']['solve']['changed'],
          j['state']['solve']['changed'] == 'N 32 -> 128')
    s, j, _ = request('POST', '/api/undo', '')
    check('undo again: N 32, alpha_ant +5% still', s == 200 and j['state']['N'] == 32 and j['state']['undo'] == 1)
    return j['state']


def edge_rows(st):
    """edge_rows is a new mesh (N 32: the rule's 1 row; 2 rows add 2 m (m - 1) = 4
    edge-connector points), solved from the current valve, not continued."""
    def points():
        s, j, _ = request('GET', '/api/valve')
        return len(j['valve']['j']) if s == 200 else -1
    n0 = points()
    s, j, _ = request('POST', '/api/set', 'rev=%d&edge_rows=2' % st['rev'])
    sv = (j or {}).get('state', {}).get('solve', {})
    n1 = points()
    check('edge_rows 2 at N 32: %d -> %d points, |F| %s' % (n0, n1, sv.get('residual')),
          s == 200 and n1 == n0 + 4 and sv.get('residual', 1) < 1e-3)
    s, j, _ = request('POST', '/api/set', 'edge_rows=1.5')
    check('edge_rows 1.5: refused (%d), naming a whole number' % s,
          s in (400, 422) and 'whole number' in json.dumps(j))
    s, j, _ = request('POST', '/api/undo', '')
    check('undo: back to the rule\'s mesh (%d points)' % points(), s == 200 and points() == n0)


def save():
    names = []
    for _ in range(2):
        s, j, _ = request('POST', '/api/save', '')
        names += [j.get('params', ''), j.get('valve', '')] if s == 200 else []
    check('save twice: %s' % names, names == ['tune-001.params', 'tune-001.mv', 'tune-002.params', 'tune-002.mv'])
    check('the files are in the start directory', all(os.path.isfile(os.path.join(START, n)) for n in names))
    s, j, _ = request('POST', '/api/save', 'path=/tmp/x')
    check('save ignores what the page sends as a name: %s' % j.get('params'), s == 200 and re.match(r'^tune-\d{3}\.params$', j['params']))


def unloaded():
    s, j, _ = request('GET', '/api/unloaded')
    v = (j or {}).get('valve') or {}
    strain = [x for x in v.get('strain', []) if x is not None]
    strain.sort()
    mid = strain[len(strain) // 2] if strain else -1
    check('unloaded: the valve of mv-constitute with strain per link (%d links, median %.3g < 0.16, the design strain)' %
          (len(strain), mid), s == 200 and len(strain) == len(v['a']) and 0 < mid < 0.16)
    check('unloaded: judged, strain extremes per region', s == 200 and len(j['judge']['strain']) > 5)


st = first_state()
pages()
no_host()
idle()
st = change(st)
bad(st)
st = collapse(st)
st = concurrent(st)
st = history(st)
edge_rows(st)
unloaded()
save()
