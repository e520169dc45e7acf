"""Rendering errors mandoc -Tlint does not see, in the pages named.

usage: python3 scripts/lint-man.py PAGE...

Prints one line per error, "PAGE:LINE: what", and exits 1 when there is
one.  Three checks:
 - a number as an argument of Fl: ".Fl -tangent 1" renders "--tangent -1"
   (Fl makes a flag of every word; the value is Cm, Ar or Li);
 - the words of the page as groff renders it (man -l) and as mandoc does
   must be the same: groff runs the cells of a -column list together
   where one is wider than its column ("beta_postb_ant,");
 - no line of groff's rendering is longer than the page where mandoc's
   is not (a -column list wider than the line sends its last column to
   the far right; a literal display is as long in both).
Without groff the last two are skipped, with a note on stderr."""
import re
import shutil
import subprocess
import sys

WIDTH = 78
MACRO = re.compile(r'^[A-Z][a-z][a-z]?$')        # Ar, Cm, Fl, Ns, Pq, Xr ...
NUMBER = re.compile(r'^(\\-|-)?([0-9]+\.?[0-9]*|\.[0-9]+)(e[-+]?[0-9]+)?$')


def numeric_flags(page, lines):
    """Fl followed, before the next macro, by a number."""
    bad = []
    for n, line in enumerate(lines, 1):
        if not line.startswith('.') or line.startswith('.\\"'):
            continue
        words = line[1:].split()
        for i, w in enumerate(words):
            if w != 'Fl':
                continue
            for v in words[i + 1:]:
                if MACRO.match(v):
                    break
                if NUMBER.match(v):
                    bad.append('%s:%d: Fl %s renders as -%s: give the value as Cm, Ar or Li' %
                               (page, n, v, v))
                    break
    return bad


def render(cmd):
    out = subprocess.run(cmd, capture_output=True, encoding='utf-8', errors='replace').stdout
    # col -b: overstrike and underline sequences out
    out = re.sub(r'.\x08', '', out)
    return out.splitlines()[1:-1]   # the header and footer lines differ by design


def words(lines):
    """The words, a word hyphenated at a line's end joined, dashes and
    quotes made one kind (the two renderers pick different glyphs)."""
    text, held = [], ''
    for line in lines:
        line = line.rstrip()
        if held:
            line = held + line.lstrip()
            held = ''
        if re.search(r'[A-Za-z][-\u2010]$', line):
            held = line[:-1]
            continue
        text.append(line)
    text.append(held)
    out = []
    for w in ' '.join(text).split():
        w = re.sub('[-\u2010\u2013\u2014]', '', w)
        w = re.sub('[`\u2018\u2019]', "'", w)
        if w:
            out.append(w)
    return out


def compare(page):
    g = render(['groff', '-mandoc', '-Tutf8', '-P-c', '-rLL=%dn' % WIDTH, page])
    m = render(['mandoc', '-Tutf8', '-Owidth=%d' % WIDTH, page])
    # a long line of a literal display is long in both: not an error
    both = set(l.strip() for l in m)
    bad = ['%s: groff renders a line of %d columns (more than %d; mandoc wraps it): %s' %
           (page, len(l.rstrip()), WIDTH, l.strip()[:60])
           for l in g if len(l.rstrip()) > WIDTH and l.strip() not in both][:3]
    gw, mw = words(g), words(m)
    for i, (a, b) in enumerate(zip(gw, mw)):
        if a != b:
            bad.append("%s: groff and mandoc differ at word %d: groff '%s', mandoc '%s' (after '%s')" %
                       (page, i + 1, a, b, ' '.join(mw[max(0, i - 4):i])))
            break
    else:
        if len(gw) != len(mw):
            bad.append('%s: groff renders %d words, mandoc %d' % (page, len(gw), len(mw)))
    return bad


def main(pages):
    bad = []
    groff = shutil.which('groff') is not None
    if not groff:
        print('lint-man: no groff: the groff checks are skipped', file=sys.stderr)
    for page in pages:
        with open(page, encoding='utf-8') as f:
            bad += numeric_flags(page, f.read().splitlines())
        if groff:
            bad += compare(page)
    for b in bad:
        print(b)
    return 1 if bad else 0


sys.exit(main(sys.argv[1:]))
