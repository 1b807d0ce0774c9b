#!/usr/bin/env python3
"""The reliability catalogue: bad input, hostile sizes, failing outputs and
degenerate rings, one row each.  Every row runs jamscope in an empty folder
and checks the exit code, that a failure is one 'jamscope: what: why' line
matching the row's message, and which files are left: exactly the row's
outputs, and never a temporary file.

usage: test_catalogue.py JAMSCOPE ROW      (one row: a meson test each)
       test_catalogue.py --list [--long]   (the rows' names)
"""
import os
import re
import signal
import struct
import subprocess
import sys
import tempfile
import time
import xml.etree.ElementTree as ET
import zlib

from png_decode import png_pixels

P = 'pattern:01'
ROWS = {}


def row(name, args, code=0, msg=None, leaves=(), long=False, check=None, setup=None):
    ROWS[name] = dict(args=args, code=code, msg=msg, leaves=list(leaves), long=long,
                      check=check, setup=setup)


def png_size(path):
    with open(path, 'rb') as f:
        head = f.read(24)
    return struct.unpack('>II', head[16:24])


def gif_frames(path):
    """(width, height, frames): the logical screen and the image
    descriptors, walked block by block."""
    with open(path, 'rb') as f:
        d = f.read()
    if d[:6] not in (b'GIF87a', b'GIF89a'):
        raise ValueError('not a GIF')
    w, h, flags = struct.unpack('<HHB', d[6:11])
    pos = 13 + (3 << ((flags & 7) + 1) if flags & 0x80 else 0)
    frames = 0
    while d[pos] != 0x3B:
        if d[pos] == 0x21:  # an extension: label, then sub-blocks
            pos += 2
        else:  # an image: descriptor, local table, LZW minimum size, sub-blocks
            frames += 1
            lflags = d[pos + 9]
            pos += 10 + (3 << ((lflags & 7) + 1) if lflags & 0x80 else 0) + 1
        while d[pos]:
            pos += d[pos] + 1
        pos += 1
    return w, h, frames


def csv_rows(path):
    """The data rows of a CSV as dicts, and its '# key=value' lines."""
    rows, notes = [], {}
    with open(path) as f:
        lines = [l.rstrip('\n') for l in f]
    head = lines[0].split(',')
    for l in lines[1:]:
        if l.startswith('# '):
            k, _, v = l[2:].partition('=')
            notes[k] = v
        else:
            rows.append(dict(zip(head, l.split(','))))
    return rows, notes


def same_every_step(init, steps, path):
    """A ring with no hole or no particle never changes: every step's
    print line, stats row and pixel row is the first one."""
    n, m, t = len(init), init.count('1'), range(steps + 1)
    if path.endswith('.txt'):
        return open(path).read() == ''.join(f'{init}  t={i}\n' for i in t)
    if path.endswith('.csv'):
        rows, notes = csv_rows(path)
        return ([r['t'] for r in rows] == [str(i) for i in t] and
                all(r['m'] == str(m) and r['moves'] == '0' and float(r['velocity']) == 0 and
                    float(r['density']) == m / n for r in rows) and
                notes.get('transient') == '0' and notes.get('period') == '1')
    if path.endswith('.png'):
        w, h, px = png_pixels(path)
        colour = (0, 0, 0) if m else (255, 255, 255)
        return w % n == 0 and h % (steps + 1) == 0 and all(p == colour for r in px for p in r)
    if path.endswith('.svg'):
        return ET.parse(path).getroot().tag.endswith('svg')
    if path.endswith('.gif'):
        w, h, frames = gif_frames(path)
        return (w, h) == (64, 48) and frames >= steps + 1
    return False


# Specs and numbers: the bad part named, with its position.
row('literal-invalid-char', ['print', '--init', '01a1'], 2,
    r"--init: invalid character 'a' at position 3")
row('spec-empty', ['print', '--init', ''], 2, r'--init: no sites given')
row('spec-length-mismatch', ['print', '--init', '0101', '-N', '6'], 2,
    r'literal has 4 sites but -N is 6')
row('spec-unknown-key', ['print', '--init', 'random:rho=0.5,colour=3', '-N', '6'], 2,
    r"unknown parameter 'colour'")
for text, msg in (('-0.1', r'rho=-0.1 is outside \[0, 1\]'),
                  ('1.5', r'rho=1.5 is outside \[0, 1\]'),
                  ('nan', r"rho=nan is not a number: invalid character 'n' at position 12"),
                  ('inf', r"rho=inf is not a number: invalid character 'i' at position 12"),
                  ('0.3x', r"rho=0.3x is not a number: invalid character 'x' at position 15"),
                  ('1/0', r'rho=1/0 divides by zero')):
    row('density-' + text.replace('/', '-over-'), ['print', '--init', 'random:rho=' + text,
                                                   '-N', '10'], 2, '--init: ' + msg)
for text, msg in (('0', r'the ring needs at least one site'),
                  ('-5', r"'-5' is not a non-negative integer: invalid character '-' at position 1"),
                  ('10x', r"'10x' is not a non-negative integer: invalid character 'x' at position 3"),
                  ('18446744073709551616', r"'18446744073709551616' is too large")):
    row('n-' + text, ['print', '--init', P, '-N', text], 2, '-N: ' + msg)
for text, msg in (('-5', r"'-5' is not a non-negative integer"),
                  ('10x', r"'10x' is not a non-negative integer: invalid character 'x' at position 3"),
                  ('18446744073709551616', r"'18446744073709551616' is too large")):
    row('steps-' + text, ['print', '--init', '0101', '--steps', text], 2, '--steps: ' + msg)
for text, msg in (('0', r'at least 1 pixel per cell'),
                  ('-5', r"'-5' is not a non-negative integer: invalid character '-'"),
                  ('10x', r"'10x' is not a non-negative integer: invalid character 'x' at position 3"),
                  ('18446744073709551616', r"'18446744073709551616' is too large \(at most 4096\)")):
    row('scale-' + text, ['diagram', '--init', '0101', '--scale', text, '-o', 'd.png'], 2,
        '--scale: ' + msg)
row('densities-bad-step', ['sweep', '-N', '10', '--densities', '0.1:0.5:x', '-o', 's.csv'], 2,
    r"--densities: 'x' is not a number: invalid character 'x' at position 9")
row('densities-reversed', ['sweep', '-N', '10', '--densities', '0.5:0.1:0.1', '-o', 's.csv'],
    2, r'A is above B')
row('window-bad', ['print', '--lattice', 'line', '--window', '0:1x', '--init', P], 2,
    r"--window: '1x' is not an integer: invalid character 'x' at position 4")
row('size-bad', ['animate', '--init', '0101', '--size', '640y480', '-o', 'a.gif'], 2,
    r"--size: '640y480' is not a size WxH")
row('fps-zero', ['animate', '--init', '0101', '--fps', '0', '-o', 'a.gif'], 2,
    r'--fps: at least 1 frame per second')
row('tracer-site-bad', ['print', '--init', '0110', '--tracer', 'forward@2x'], 2,
    r"--tracer: '2x' is not an integer: invalid character 'x' at position 10")

# Sizes: products that wrap 32 and 64 bits, and each format's limits.
row('wrap-32-width', ['diagram', '--init', P, '-N', '1048576', '--scale', '4096', '-o', 'd.png'],
    2, r"d.png: a 4294967296 x 4096-pixel image exceeds PNG's 2\^31-1 pixels a side; use "
       r'--width/--height or a smaller --scale')
row('wrap-64-steps', ['diagram', '--init', P, '-N', '10', '--steps', '18446744073709551615',
                      '--scale', '16', '-o', 'd.png'], 2, r'--steps: .* is too large')
row('wrap-64-road', ['print', '--model', 'road2d', '-N', '4294967296', '-K', '4294967296',
                     '--init', P], 2, r"-K: a 4294967296 x 4294967296 road needs .* memory")
row('memory-ring', ['print', '--init', P, '-N', '1000000000000'], 2,
    r"more than this machine's .* of memory")
row('memory-nasch', ['print', '--model', 'nasch', '--init', 'random:rho=0.5', '-N',
                     '400000000000'], 2, r"more than this machine's .* of memory")
row('png-over-side', ['diagram', '--init', P, '-N', '100', '--width', '2147483648', '-o',
                      'd.png'], 2, r"--width: '2147483648' is too large \(at most 2147483647\)")
row('png-over-height', ['diagram', '--init', P, '-N', '10', '--steps', '1000000',
                        '--scale', '4096', '-o', 'd.png'], 2, r"exceeds PNG's 2\^31-1")
row('png-under-side', ['diagram', '--init', P, '-N', '2147483647', '--scale', '1', '-o',
                       'd.png'], 0, leaves=['d.png'], long=True,
    check=lambda: png_size('d.png') == (2147483647, 1))
# libpng refuses rows over 10^6 pixels unless told otherwise: jamscope raises it.
row('png-libpng-user-limit', ['diagram', '--init', P, '-N', '1000001', '--scale', '1', '-o',
                              'd.png'], 0, leaves=['d.png'],
    check=lambda: png_size('d.png') == (1000001, 1))
# Averaging exactly needs a cell-pixel ratio with few enough factors: a
# prime ring into one column fewer, over 2^40 frames, is refused at once.
row('area-too-few-factors', ['diagram', '--init', 'random:m=1000,seed=1', '-N', '1000003',
                             '--steps', '1099511627775', '--width', '1000002', '--height', '3',
                             '-o', 'd.png'], 1, r"too few common factors to average exactly")
row('gif-over-side', ['animate', '--init', '0101', '--size', '65536x100', '-o', 'a.gif'], 2,
    r"--size: '65536' is too large \(at most 8192\)")
row('gif-under-side', ['animate', '--init', '0101', '--size', '8192x48', '-o', 'a.gif'], 0,
    leaves=['a.gif'], check=lambda: open('a.gif', 'rb').read(10)[6:10] == b'\x00\x20\x30\x00')
# Cairo's image surfaces stop at 32767 pixels: a figure's raster is
# averaged into at most 2048 a side, so a huge ring still draws.
row('cairo-wide-ring', ['diagram', '--axes', '--init', 'random:rho=0.5', '-N', '100000',
                        '--steps', '10', '-o', 'f.png'], 0, leaves=['f.png'],
    check=lambda: (lambda w, h, px: w >= 100 and len({p for r in px for p in r}) > 2)(
        *png_pixels('f.png')))

# Outputs that cannot be written.
row('output-missing-folder', ['stats', '--init', '0101', '-o', 'nope/x.csv'], 1,
    r'nope/x.csv: cannot create a file here')
row('output-onto-folder', ['diagram', '--init', '0101', '-o', '.'], 2, r'is a folder')
row('output-dev-full', ['stats', '--init', P, '-N', '5000', '--steps', '100', '-o',
                        '/dev/full'], 1, r'write failed: No space left on device')
row('output-dev-full-png', ['diagram', '--init', P, '-N', '5000', '--steps', '100', '-o',
                            '/dev/full'], 1, r'write failed')
# Errors cairo and giflib report only when the file is finished.
for ext, args in (('pdf', ['diagram', '--axes', '--init', 'random:rho=0.5', '-N', '400',
                           '--steps', '400']),
                  ('svg', ['plot', 'fundamental', '-N', '50', '--seeds', '1']),
                  ('png', ['diagram', '--axes', '--init', '0110']),
                  ('gif', ['animate', '--init', 'random:rho=0.5', '-N', '50', '--steps', '5',
                           '--size', '320x200'])):
    row('output-dev-full-' + ext, args + ['-o', 'full.' + ext], 1, r'write failed',
        leaves=['full.' + ext], setup=lambda ext=ext: os.symlink('/dev/full', 'full.' + ext))
row('output-closed-pipe', ['print', '--init', P, '-N', '1000', '--steps', '1000', '-o', '-'],
    1, r'stdout: write failed: Broken pipe')
row('output-closed-pipe-png', ['diagram', '--init', P, '-N', '1000', '--steps', '1000', '-o',
                               '-'], 1, r'write failed: Broken pipe')

# Degenerate rings: a defined result or a clear error, for every command.
for label, init in (('empty', '0000'), ('full', '1111'), ('n1-empty', '0'), ('n1-full', '1')):
    def same(path, steps=3, init=init):
        return lambda: same_every_step(init, steps, path)
    row(f'{label}-print', ['print', '--init', init, '--steps', '3', '-o', 'p.txt'],
        leaves=['p.txt'], check=same('p.txt'))
    row(f'{label}-stats', ['stats', '--init', init, '--steps', '3', '-o', 's.csv'],
        leaves=['s.csv'], check=same('s.csv'))
    row(f'{label}-speedy', ['stats', '--model', 'speedy', '--init', init, '--steps', '3', '-o',
                            's.csv'], leaves=['s.csv'], check=same('s.csv'))
    row(f'{label}-diagram', ['diagram', '--init', init, '--steps', '3', '-o', 'd.png'],
        leaves=['d.png'], check=same('d.png'))
    row(f'{label}-figure', ['diagram', '--axes', '--worldlines', '--init', init, '--steps', '3',
                            '-o', 'f.svg'], leaves=['f.svg'], check=same('f.svg'))
    row(f'{label}-animate', ['animate', '--init', init, '--steps', '2', '--size', '64x48', '-o',
                             'a.gif'], leaves=['a.gif'], check=same('a.gif', 2))
    if init.count('1') < 2:
        row(f'{label}-tracer', ['print', '--init', init, '--tracer', 'forward'], 2,
            r'--tracer: a tracer needs at least two particles')
    else:
        # Every site full: the tracer never finds a hole to pass, nothing moves.
        row(f'{label}-tracer', ['stats', '--init', init, '--tracer', 'forward', '-o', 't.csv'],
            leaves=['t.csv'], check=lambda: all(
                r['moves'] == '0' and r['m'] == '4' for r in csv_rows('t.csv')[0]) and
            len(csv_rows('t.csv')[0]) >= 1)
# The random model on the same rings: nothing can move, whatever it draws.
for label, init in (('empty', '0000'), ('full', '1111'), ('n1-empty', '0'), ('n1-full', '1')):
    speeds = init.replace('0', '.').replace('1', '0')
    row(f'{label}-nasch-print', ['print', '--model', 'nasch', '--vmax', '3', '--p', '0.5',
                                 '--init', init, '--steps', '3', '-o', 'p.txt'],
        leaves=['p.txt'], check=lambda speeds=speeds: open('p.txt').read() == ''.join(
            f'{speeds}  t={i}\n' for i in range(4)))
    row(f'{label}-nasch-stats', ['stats', '--model', 'nasch', '--init', init, '--steps', '3',
                                 '-o', 's.csv'], leaves=['s.csv'],
        check=lambda: (lambda rows, notes: len(rows) == 4 and
                       all(r['moves'] == '0' for r in rows) and
                       float(notes['mean_velocity']) == 0 and notes['period'] == '')(
                           *csv_rows('s.csv')))
row('empty-road', ['stats', '--model', 'road2d', '--init', '000/000', '--steps', '2', '-o',
                   's.csv'], leaves=['s.csv'],
    check=lambda: [(r['t'], r['m'], r['moves'], r['lane_left'], r['lane_right'])
                   for r in csv_rows('s.csv')[0]] == [(str(t), '0', '0', '0', '0')
                                                      for t in range(3)])
# Every site of both rows full: nothing moves, every cell of both panels
# black, the separating column in another colour.
row('full-road', ['diagram', '--model', 'road2d', '--init', '111/111', '--steps', '2', '-o',
                  'd.png'], leaves=['d.png'],
    check=lambda: (lambda w, h, px: sum(p == (0, 0, 0) for r in px for p in r) >= 2 * 3 * 3 and
                   all(p != (255, 255, 255) for r in px for p in r))(*png_pixels('d.png')))
# Density 0 and 1 on one site: no flow either way.
row('sweep-extremes', ['sweep', '-N', '1', '--densities', '0:1:1', '-o', 's.csv'],
    leaves=['s.csv'], check=lambda: [(float(r['rho']), float(r['velocity']), float(r['flow']))
                                     for r in csv_rows('s.csv')[0]] == [(0, 0, 0), (1, 0, 0)])
row('steps-zero-diagram', ['diagram', '--init', '0110', '--steps', '0', '-o', 'd.png'],
    leaves=['d.png'], check=lambda: png_size('d.png')[1] > 0)
# 0101... on the line: five particles in ten sites, every one free.
row('steps-zero-line', ['stats', '--lattice', 'line', '--window', '0:9', '--init', P,
                        '--steps', '0', '-o', 's.csv'], leaves=['s.csv'],
    check=lambda: [(r['t'], r['m'], r['free'], float(r['density']))
                   for r in csv_rows('s.csv')[0]] == [('0', '5', '5', 0.5)])
row('steps-zero-animate', ['animate', '--init', '0110', '--steps', '0', '--size', '64x48',
                           '-o', 'a.gif'], leaves=['a.gif'],
    check=lambda: gif_frames('a.gif')[:2] == (64, 48) and gif_frames('a.gif')[2] >= 1)

# Interrupted: the existing target keeps its bytes, no temporary file.
for sig, code in (('INT', 130), ('TERM', 143)):
    row(f'signal-{sig.lower()}-png', ['diagram', '--init', 'random:rho=0.5', '-N', '20000',
                                      '--steps', '10000000', '--width', '500', '-o', 'd.png'],
        code, None, leaves=['d.png'])
    ROWS[f'signal-{sig.lower()}-png']['signal'] = getattr(signal, 'SIG' + sig)
row('signal-int-gif', ['animate', '--init', 'random:rho=0.5', '-N', '400', '--steps', '100000',
                       '--size', '320x200', '-o', 'a.gif'], 130, None, leaves=['a.gif'])
ROWS['signal-int-gif']['signal'] = signal.SIGINT


def run_row(jamscope, name):
    r = ROWS[name]
    problems = []
    with tempfile.TemporaryDirectory(prefix='jamscope-cat-') as d:
        os.chdir(d)
        os.umask(0o022)
        if r['setup']:
            r['setup']()
        args = [jamscope] + r['args']
        if 'signal' in r:
            # An existing target, a long run, an interrupt once it is busy.
            target = r['leaves'][0]
            with open(target, 'wb') as f:
                f.write(b'the previous version\n')
            p = subprocess.Popen(args, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
            # Busy once it holds its temporary: a file with no name yet
            # (O_TMPFILE: "#N (deleted)" among its descriptors) or, where
            # the file system has none, a named one.
            def holds_temporary():
                if any('.tmp.' in n for n in os.listdir('.')):
                    return True
                try:
                    fds = os.listdir(f'/proc/{p.pid}/fd')
                except OSError:
                    return False
                for fd in fds:
                    try:
                        link = os.readlink(f'/proc/{p.pid}/fd/{fd}')
                    except OSError:
                        continue
                    if link.startswith(os.getcwd() + '/#') and link.endswith('(deleted)'):
                        return True
                return False
            for _ in range(200):
                time.sleep(0.05)
                if holds_temporary():
                    break
            time.sleep(0.3)
            p.send_signal(r['signal'])
            _, err = p.communicate(timeout=60)
            code = p.returncode if p.returncode >= 0 else 128 - p.returncode
            if open(target, 'rb').read() != b'the previous version\n':
                problems.append('the existing target was changed')
        elif name.startswith('output-closed-pipe'):
            rd, wr = os.pipe()
            os.close(rd)
            p = subprocess.run(args, stdout=wr, stderr=subprocess.PIPE)
            os.close(wr)
            code, err = p.returncode, p.stderr
        else:
            p = subprocess.run(args, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                               stdin=subprocess.DEVNULL)
            code, err = p.returncode, p.stderr
        err = err.decode('utf-8', 'replace')
        if code != r['code']:
            problems.append(f'exit {code}, expected {r["code"]}')
        lines = err.splitlines()
        if r['code'] not in (0, 130, 143):
            if len(lines) != 1 or not re.match(r'^jamscope: \S+: .+', lines[0]):
                problems.append("stderr is not one 'jamscope: what: why' line")
            if r['msg'] and not re.search(r['msg'], err):
                problems.append(f'stderr does not match {r["msg"]!r}')
        elif r['code'] == 0 and err:
            problems.append('a successful run wrote to stderr')
        left = sorted(os.listdir('.'))
        if left != sorted(r['leaves']):
            problems.append(f'files left: {left}, expected {sorted(r["leaves"])}')
        for f in r['leaves'] if r['code'] == 0 else []:
            mode = os.stat(f).st_mode & 0o777
            if mode != 0o644:
                problems.append(f'{f} has mode {mode:o}, not 644 (umask 022)')
        if not problems and r['check']:
            try:
                ok, why = r['check'](), ''
            except (OSError, ValueError, IndexError, KeyError, struct.error, zlib.error,
                    ET.ParseError) as e:
                ok, why = False, f': {e!r}'
            if not ok:
                problems.append('the output is not what the row expects' + why)
        os.chdir('/')
    print('$', ' '.join(args))
    print(err, end='')
    for p in problems:
        print('FAIL:', p)
    return 1 if problems else 0


if __name__ == '__main__':
    if sys.argv[1] == '--list':
        long = '--long' in sys.argv
        print('\n'.join(n for n, r in ROWS.items() if r['long'] == long))
        sys.exit(0)
    sys.exit(run_row(os.path.abspath(sys.argv[1]), sys.argv[2]))
