#!/usr/bin/env python3
"""Files and arguments from other people, as an attacker would craft them
(issue 33): crafted sweep shards and partial files, gallery specs that try
to write outside their folder, endless or huge pattern files, extreme
numbers, long names, signals and control bytes.  Each must end in exit 2
(or a correct result) with one line on stderr, nothing written outside
the output, no temporary file left.

usage: test_hostile.py JAMSCOPE
"""
import os
import re
import resource
import signal
import subprocess
import sys
import tempfile
import threading
import time

J = os.path.abspath(sys.argv[1])
fails = []


def check(ok, what):
    print(('ok   ' if ok else 'FAIL ') + what)
    if not ok:
        fails.append(what)


def run(*args, code=None, stdin=None, timeout=60, **kw):
    p = subprocess.run([J] + [str(a) for a in args], capture_output=True, stdin=stdin,
                       timeout=timeout, **kw)
    p.out = p.stdout.decode(errors='replace')
    p.err = p.stderr.decode(errors='replace')
    if code is not None and p.returncode != code:
        print(f'  exit {p.returncode}, expected {code}: {args}\n  {p.err}')
    return p


def one_line(p):
    return p.err.count('\n') == 1 and p.err.startswith('jamscope: ')


def leftovers():
    return sorted(n for n in os.listdir('.') if '.tmp.' in n)


def refused(p, pattern, what, out=None):
    ok = p.returncode == 2 and one_line(p) and re.search(pattern, p.err) is not None
    if out:
        ok = ok and not os.path.exists(out)
    check(ok and not leftovers(),
          f'{what}: exit 2, one line /{pattern}/ ({p.returncode}: {p.err.strip()[:160]})')


def edit(src, dst, line, old, new):
    lines = open(src).read().split('\n')
    assert old in lines[line], (src, line, old)
    lines[line] = lines[line].replace(old, new, 1)
    open(dst, 'w').write('\n'.join(lines))


def merge(*files, out='m.csv'):
    return run('sweep', '--merge', *files, '-o', out)


with tempfile.TemporaryDirectory() as top:
    os.chdir(top)
    os.mkdir('w')
    os.chdir('w')

    # ---- sweep shards --------------------------------------------------
    A = ['-N', '40', '--densities', '0.1:0.9:0.2', '--seeds', '2', '--tracer']
    run('sweep', *A, '-o', 'whole.csv', code=0)
    for i in (1, 2):
        run('sweep', *A, '--shard', f'{i}/2', '-o', f's{i}.csv', code=0)
    p = merge('s1.csv', 's2.csv')
    check(p.returncode == 0 and open('m.csv').read() == open('whole.csv').read(),
          'honest shards still merge into the unsharded CSV byte for byte')
    os.unlink('m.csv')

    for bad in ('1/0', '0/2', '3/2', '1/99999999999', '01/2', '+1/2', '1/2x'):
        edit('s1.csv', 'bad.csv', 0, 'shard 1/2', f'shard {bad}')
        refused(merge('bad.csv', 's2.csv'), r'bad\.csv', f'a shard line "shard {bad}"', 'm.csv')
    edit('s1.csv', 'bad.csv', 0, 'densities=0.10000000000000001+0.20000000000000004*5',
         'densities=0+9.9999999999999995e-07*1000000')
    text = open('bad.csv').read().replace('seeds=2', 'seeds=1000')
    open('bad.csv', 'w').write(text)
    open('bad2.csv', 'w').write(open('s2.csv').read().replace(
        'densities=0.10000000000000001+0.20000000000000004*5',
        'densities=0+9.9999999999999995e-07*1000000').replace('seeds=2', 'seeds=1000'))
    before = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss
    p = merge('bad.csv', 'bad2.csv')
    after = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss
    refused(p, r'bad\.csv:3', 'a header claiming 10^9 points for a file of 10 rows', 'm.csv')
    check(after < 200 * 1024, f'... and it takes no more memory than the file ({after} KiB peak, '
          f'{before} before)')
    for field, value in (('densities=0.10000000000000001+0.20000000000000004*5',
                          'densities=nan+nan*5'),
                         ('densities=0.10000000000000001+0.20000000000000004*5',
                          'densities=0.1+inf*5'),
                         ('N=40', 'N=0'), ('N=40', 'N=-40'), ('seeds=2', 'seeds=0'),
                         ('tracer=1', 'tracer=7'), ('model=slow', 'model=fast'),
                         ('tracer=1', 'tracer=1 extra=1')):
        edit('s1.csv', 'bad.csv', 0, field, value)
        edit('s2.csv', 'bad2.csv', 0, field, value)
        refused(merge('bad.csv', 'bad2.csv'), r'bad\.csv: its sweep line cannot be read',
                f'a sweep line with {value}', 'm.csv')

    rows = open('s1.csv').read().split('\n')
    # Every field of a row is checked: a formula, a NaN, a velocity that is
    # not the row's exact one, a wrong seed, K or m, an extra field.
    cells = rows[2].split(',')
    for k, value, name in ((0, '=cmd|calc', 'a formula as rho'),
                           (2, '=cmd|calc', 'a formula as velocity'),
                           (2, 'nan', 'NaN as velocity'), (2, '0.5', 'a velocity not m\'s'),
                           (1, '2', 'another seed'), (3, '+0.1', 'a flow with a sign'),
                           (6, '=1+1', 'a formula as a tracer speed'),
                           (6, 'inf', 'an infinite tracer speed'),
                           (8, '5', 'another m'), (9, '1/0', 'a velocity over 0')):
        c = list(cells)
        c[k] = value
        bad = rows[:2] + [','.join(c)] + rows[3:]
        open('bad.csv', 'w').write('\n'.join(bad))
        refused(merge('bad.csv', 's2.csv'), r'bad\.csv:3: field', f'a row with {name}', 'm.csv')
    open('bad.csv', 'w').write('\n'.join(rows[:2] + [rows[2] + ',1'] + rows[3:]))
    refused(merge('bad.csv', 's2.csv'), r'bad\.csv:3: 11 fields', 'a row with a field more',
            'm.csv')
    open('bad.csv', 'w').write('\n'.join(rows[:-1] + [rows[2], '']))
    refused(merge('bad.csv', 's2.csv'), r'bad\.csv:\d+: holds more than', 'an extra row',
            'm.csv')
    open('bad.csv', 'w').write('\n'.join(rows[:2] + ['0' * 100000] + rows[3:]))
    refused(merge('bad.csv', 's2.csv'), r'bad\.csv:3: longer than any row', 'a 100 kB row',
            'm.csv')
    open('bad.csv', 'wb').write('\n'.join(rows[:2]).encode() + b'\n0.1,1\x00,1\n')
    refused(merge('bad.csv', 's2.csv'), r'bad\.csv:3', 'a row with a NUL byte', 'm.csv')

    # The open road's shards: the same checks, its own sweep line and rows.
    O = ['--lattice', 'open', '-N', '30', '--model', 'nasch', '--vmax', '1', '--p', '0.25',
         '--alpha', '0.25:1:0.25', '--beta', '0.5:1:0.5', '--seeds', '2', '--steps', '400']
    run('sweep', *O, '-o', 'owhole.csv', code=0)
    for i in (1, 2):
        run('sweep', *O, '--shard', f'{i}/2', '-o', f'o{i}.csv', code=0)
    p = merge('o2.csv', 'o1.csv')
    check(p.returncode == 0 and open('m.csv').read() == open('owhole.csv').read(),
          'open shards merge into the unsharded CSV byte for byte')
    os.unlink('m.csv')
    head = open('o1.csv').read().split('\n')[0]
    ident = head.split(': ', 1)[1]
    grid = 'alpha=0.25+0.25*4'
    assert grid in ident, ident
    for old_, new_ in ((grid, 'alpha=1.0000000000000001e-05+1.0000000000000001e-05*100000'),
                       (grid, 'alpha=nan+0.25*4'), (grid, 'alpha=0.5+0.25*4'),
                       ('N=30', 'N=1'), ('seeds=2', 'seeds=0'), ('vmax=1', 'vmax=0'),
                       ('p=0.25', 'p=2'), ('steps=400', 'steps=400 extra=1'),
                       ('warmup=200', 'warmup=401')):
        edit('o1.csv', 'bad.csv', 0, old_, new_)
        edit('o2.csv', 'bad2.csv', 0, old_, new_)
        refused(merge('bad.csv', 'bad2.csv'), r'bad\.csv', f'an open sweep line with {new_}',
                'm.csv')
    # A line claiming 10^6 cells for a file of 4 rows: refused on the rows,
    # with nothing allocated for the claim.
    for src, dst in (('o1.csv', 'bad.csv'), ('o2.csv', 'bad2.csv')):
        edit(src, dst, 0, 'alpha=0.25+0.25*4 beta=0.5+0.5*2',
             'alpha=0.001+0.001*1000 beta=0.001+0.001*1000')
    before = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss
    p = merge('bad.csv', 'bad2.csv')
    after = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss
    refused(p, r'bad\.csv', 'an open line claiming 10^6 cells for 4 rows', 'm.csv')
    check(after < 200 * 1024, f'... in no more memory than the file ({after} KiB peak)')
    orows = open('o1.csv').read().split('\n')
    cells = orows[2].split(',')
    for k, value, name in ((0, '0.3', 'another alpha'), (3, 'nan', 'NaN as current'),
                           (3, '=1+1', 'a formula as current'), (3, '-0.1', 'a negative current'),
                           (3, cells[3] + '0', 'a current not as printed'),
                           (5, '1.5', 'a density above 1'), (7, '0.5', 'another prediction'),
                           (8, '31', 'another N'), (10, '0.5', 'another p')):
        c = list(cells)
        c[k] = value
        open('bad.csv', 'w').write('\n'.join(orows[:2] + [','.join(c)] + orows[3:]))
        refused(merge('bad.csv', 'o2.csv'), r'bad\.csv:3: ', f'an open row with {name}', 'm.csv')
    open('bad.csv', 'w').write('\n'.join(orows[:-1] + [orows[2], '']))
    refused(merge('bad.csv', 'o2.csv'), r'bad\.csv:\d+: holds more than', 'an extra open row',
            'm.csv')
    open('bad.csv', 'w').write('\n'.join(orows)[:-5])
    refused(merge('bad.csv', 'o2.csv'), r'bad\.csv', 'a torn open shard', 'm.csv')
    refused(merge('o1.csv', 'o1.csv'), r'given twice', 'an open shard twice', 'm.csv')
    refused(merge('o1.csv'), r'missing', 'an open shard missing', 'm.csv')
    refused(merge('o1.csv', 's2.csv'), r's2\.csv', 'an open shard with a density one', 'm.csv')

    # Roads and the random model: their rows are checked too.
    R = ['--model', 'road2d', '-K', '1,2', '--lane-change', 'left-first,none', '-N', '12',
         '--densities', '0.25:0.75:0.25']
    run('sweep', *R, '-o', 'road.csv', code=0)
    for i in (1, 2, 3):
        run('sweep', *R, '--shard', f'{i}/3', '-o', f'road{i}.csv', code=0)
    p = merge('road3.csv', 'road1.csv', 'road2.csv')
    check(p.returncode == 0 and open('m.csv').read() == open('road.csv').read(),
          'road shards merge into the unsharded CSV')
    os.unlink('m.csv')
    rows = open('road1.csv').read().split('\n')
    c = rows[2].split(',')
    c[-2] = '3'
    open('bad.csv', 'w').write('\n'.join(rows[:2] + [','.join(c)] + rows[3:]))
    refused(merge('bad.csv', 'road2.csv', 'road3.csv'), r'bad\.csv:3: field \d+ \(K\)',
            'a road row with another K', 'm.csv')
    N = ['--model', 'nasch', '--vmax', '3', '--p', '0.25', '-N', '40', '--densities',
         '0.1:0.5:0.2', '--seeds', '2', '-T', '60']
    for i in (1, 2):
        run('sweep', *N, '--shard', f'{i}/2', '-o', f'n{i}.csv', code=0)
    rows = open('n1.csv').read().split('\n')
    c = rows[2].split(',')
    c[2] = '3.5'
    open('bad.csv', 'w').write('\n'.join(rows[:2] + [','.join(c)] + rows[3:]))
    refused(merge('bad.csv', 'n2.csv'), r'bad\.csv:3: field 3 \(velocity\)',
            'a random row faster than vmax', 'm.csv')
    check(merge('n1.csv', 'n2.csv').returncode == 0, 'honest random shards merge')
    os.unlink('m.csv')

    # ---- the partial file --------------------------------------------
    os.symlink(os.path.join(top, 'elsewhere'), 'p.csv.partial')
    p = run('sweep', *A, '-o', 'p.csv')
    refused(p, r'p\.csv\.partial: is a symbolic link', 'a dangling link as the partial file')
    check(not os.path.exists(os.path.join(top, 'elsewhere')) and not os.path.exists('p.csv'),
          'nothing is made where the link points, and no output')
    os.unlink('p.csv.partial')
    os.symlink('whole.csv', 'p.csv.partial')
    before = open('whole.csv').read()
    refused(run('sweep', *A, '-o', 'p.csv'), r'symbolic link', 'a link to a file as the partial')
    check(open('whole.csv').read() == before, '... and the file it points to is untouched')
    os.unlink('p.csv.partial')
    # A crafted row in a partial file is computed again, not copied.
    run('sweep', *A, '--shard', '1/2', '-o', 'again.csv', code=0)
    shard = open('again.csv').read().split('\n')
    with open('c.csv.partial', 'w') as f:
        f.write(shard[0].replace('# jamscope sweep shard 1/2: ',
                                 '# jamscope sweep partial: shard 1/2 ') + '\n')
        f.write('0\t=cmd|calc,1,1,0.1,0,40,1,-9,4,1/1\n')
        f.write('2\t' + shard[3] + '\n')
    p = run('sweep', *A, '--shard', '1/2', '-o', 'c.csv')
    check(p.returncode == 0 and 'resumed 1 of' in p.out and
          open('c.csv').read() == open('again.csv').read(),
          f'a crafted row in a partial file is computed again ({p.out.strip()})')

    # Two runs of the same sweep into one output: the second is told so.
    # (the random model: its points take steps, not a jump to the regime)
    B = ['--model', 'nasch', '--vmax', '5', '--p', '0.3', '-N', '5000', '--densities',
         '0.05:0.95:0.05', '-T', '60000', '--threads', '1']
    first = subprocess.Popen([J, 'sweep'] + B + ['-o', 'two.csv'], stdout=subprocess.PIPE,
                             stderr=subprocess.PIPE)
    for _ in range(6000):  # under way: its partial file holds a row
        if os.path.exists('two.csv.partial') and open('two.csv.partial').read().count('\n') > 1:
            break
        time.sleep(0.01)
    p = run('sweep', *B, '-o', 'two.csv')
    first.communicate()
    check(p.returncode == 2 and one_line(p) and 'another jamscope is running this sweep' in p.err,
          f'a second run of the running sweep is told why it stops ({p.err.strip()})')
    run('sweep', *B, '-o', 'ref.csv', code=0)
    check(first.returncode == 0 and open('two.csv').read() == open('ref.csv').read() and
          not os.path.exists('two.csv.partial'),
          'the first run ends with the right CSV and no partial file')

    # A failed write says why.
    def small_files():
        resource.setrlimit(resource.RLIMIT_FSIZE, (300, 300))
    p = subprocess.run([J, 'sweep'] + A + ['-o', 'big.csv'], capture_output=True, text=True,
                       preexec_fn=small_files)
    check(p.returncode == 1 and re.search(r'write failed: File too large', p.stderr),
          f'a sweep that cannot write says why ({p.stderr.strip()})')
    for n in os.listdir('.'):
        if n.startswith('big.csv'):
            os.unlink(n)

    # ---- gallery specs -------------------------------------------------
    victim = os.path.join(top, 'victim.txt')
    for spelling in (f'-o ok.txt --output={victim}', f'-o ok.txt --outp {victim}',
                     f'-o ok.txt --output {victim}', f'-o ok.txt -o{victim}',
                     '-o ok.txt --output=../victim.txt', '-o ok.txt -o../victim.txt',
                     '-o../victim.txt', f'--output={victim}'):
        open('spec.md', 'w').write('# g\n\n```sh\njamscope print --init 0011 -T 2 '
                                   f'{spelling}\n```\n')
        p = run('gallery', '-o', 'gal', 'spec.md')
        check(p.returncode == 2 and one_line(p) and not os.path.exists(victim),
              f'a gallery line "{spelling}": exit 2, nothing outside ({p.err.strip()[:120]})')
    os.symlink(victim, os.path.join('gal', 'ok.txt'))
    open('spec.md', 'w').write('# g\n\n```sh\njamscope print --init 0011 -T 2 -o ok.txt\n```\n')
    p = run('gallery', '-o', 'gal', 'spec.md')
    check(p.returncode == 2 and not os.path.exists(victim),
          f'a link planted in the gallery folder is not written through ({p.err.strip()[:100]})')
    os.unlink(os.path.join('gal', 'ok.txt'))
    os.symlink(victim, os.path.join('gal', 'index.html'))
    p = run('gallery', '-o', 'gal', 'spec.md')
    check(p.returncode == 2 and not os.path.exists(victim) and one_line(p),
          f'a link planted as the gallery\'s index.html is refused ({p.err.strip()[:100]})')
    os.unlink(os.path.join('gal', 'index.html'))
    # The page is the spec's text, escaped; its links stay in the folder.
    open('spec.md', 'w').write(
        '# <script>alert(1)</script>\n\nA <img src=x onerror=alert(1)> "quoted" & more,\n'
        '[run](javascript:alert(1)) [up](../victim.txt) [abs](/etc/passwd) '
        '[web](https://example.org/a?b=1&c="2") [in](ok.txt" onclick="x) '
        '![ok](images/ok.png) `<b>` ![y](../y.png) ![j](javascript:alert(1))\n\n'
        '| <i>a</i> | b |\n|---|---|\n| x | [y](../y.png) |\n\n'
        '```sh\njamscope diagram --init 0011 -T 2 -o ok.png\n```\n')
    p = run('gallery', '-o', 'gal', 'spec.md')
    for image in ('images/ok.txt" onload="x', 'images/../y.png', 'images/a b.png'):
        bad = ('# g\n\n![pic](' + image + ')\n\n```sh\n'
               'jamscope print --init 0011 -T 2 -o ok.txt\n```\n')
        open('spec2.md', 'w').write(bad)
        p2 = run('gallery', '-o', 'gal2', 'spec2.md')
        check(p2.returncode == 2 and one_line(p2) and not os.path.exists('gal2'),
              f'the image link {image!r} is refused before anything runs ({p2.err.strip()[:90]})')
    page = open(os.path.join('gal', 'index.html'), encoding='utf-8').read() if \
        p.returncode == 0 else ''
    body = page[page.find('<body>'):]
    check(p.returncode == 0 and '<script' not in body and '<img src=x' not in body and
          'onerror' not in body.replace('onerror=alert(1)&gt;', '') and
          'javascript:' not in body.replace('[run](javascript:', '') and
          'href="../' not in body and 'href="/' not in body and 'src="../' not in body and
          'onclick="' not in body and '<i>' not in body and '<b>' not in body and
          '<img src="ok.png" alt="ok">' in body and '&lt;script&gt;' in body and
          body.count('<img') == 1,
          f'a hostile spec\'s page is its text escaped, links inside the folder '
          f'({p.returncode}: {body[:300]!r})')

    # ---- pattern files -------------------------------------------------
    with open('/dev/urandom', 'rb') as rnd:
        t = time.time()
        p = run('print', '--init', '@-', '-T', '1', stdin=rnd, timeout=30)
    refused(p, r'--init: -: line \d+, column \d+', f'@- from /dev/urandom ({time.time() - t:.2f} s)')
    os.mkfifo('fifo')
    feeder = threading.Thread(target=lambda: subprocess.run(
        ['sh', '-c', 'cat /dev/urandom > fifo'], stderr=subprocess.DEVNULL))
    feeder.daemon = True
    feeder.start()
    refused(run('print', '--init', '@fifo', '-T', '1', timeout=30), r'--init: fifo:',
            'a FIFO fed from /dev/urandom')
    with open('sparse', 'wb') as f:
        f.truncate(2 << 30)
    t = time.time()
    p = run('print', '--init', '@sparse', '-T', '1')
    refused(p, r'byte 0x00 cannot be in a pattern file',
            f'a 2 GB sparse file ({time.time() - t:.2f} s)')
    os.unlink('sparse')
    with open('comments', 'w') as f:
        line = '#' + 'a' * 99 + '\n'
        f.write(line * 200000)
    refused(run('print', '--init', '@comments', '-T', '1'), r'more blanks and comments',
            '20 MB of comments and nothing else')
    open('ok.txt', 'w').write('# a pattern\n0011\n0110\n')
    p = run('print', '--model', 'road2d', '--init', '@ok.txt', '-T', '0', code=0)
    check(p.out == '0011/0110  t=0\n', f'an honest pattern file still reads ({p.out.strip()})')

    # ---- a sweep's CSV edited by hand, for plot --from --------------
    if run('plot', '--help').out.count('--from'):
        for name, text, pattern in (
                ('formula.csv', 'rho,velocity\n0.5,=cmd|calc\n', r'line 2: a velocity'),
                ('nan.csv', 'rho,velocity\n0.5,nan\n', r'line 2: a velocity'),
                ('rho.csv', 'rho,velocity\n0.5x,1\n', r'line 2: not a row'),
                ('long.csv', 'a' * 100000, r'line 1: not a sweep\'s CSV header')):
            open(name, 'w').write(text)
            refused(run('plot', 'fundamental', '--from', name, '-o', 'p.svg'), pattern,
                    f'plot --from {name}', 'p.svg')
        with open('/dev/zero', 'rb') as zero:
            p = run('plot', 'fundamental', '--from', '-', '-o', 'p.svg', stdin=zero, timeout=30)
        refused(p, r'-: line 1', 'plot --from - < /dev/zero (no newline, ever)', 'p.svg')

    # ---- numbers at the edges ----------------------------------------
    p = run('print', '--lattice', 'line', '--window', '0:5', '--init',
            'jam:m=5,at=-9223372036854775808', '-T', '1', code=0)
    check(p.returncode == 0 and p.out == '000000  t=0\n000000  t=1\n',
          'a jam at the line\'s far end leaves the window empty (no overflow)')
    p = run('print', '--lattice', 'line', '--window', '-3:3', '--init', 'jam:m=5,at=-2', '-T', '1')
    check(p.out == '0111110  t=0\n0111101  t=1\n', 'a jam in the window still moves')

    # ---- output names and signals ------------------------------------
    long = 'x' * 250 + '.png'
    p = run('diagram', '--init', '0011011100010', '-T', '7', '-o', long)
    check(p.returncode == 0 and os.path.getsize(long) > 0 and not leftovers(),
          'a 254-character output name works')
    os.unlink(long)
    long = 'y' * 251 + '.csv'
    p = run('sweep', *A, '-o', long)
    check(p.returncode == 0 and open(long).read() == open('whole.csv').read() and
          not [n for n in os.listdir('.') if 'partial' in n],
          'a sweep into a 255-character name (its partial file\'s name shortened)')
    os.unlink(long)
    for sig in ('HUP', 'USR1', 'USR2', 'ALRM', 'QUIT', 'TERM', 'KILL'):
        open('s.png', 'w').write('before\n')
        q = subprocess.Popen([J, 'diagram', '--init', 'random:rho=0.5,seed=1', '-N', '20000',
                              '-T', '10000000', '--width', '400', '-o', 's.png'],
                             stderr=subprocess.PIPE)
        for _ in range(200):  # busy: it holds its (nameless) temporary
            time.sleep(0.02)
            try:
                links = [os.readlink(f'/proc/{q.pid}/fd/{fd}')
                         for fd in os.listdir(f'/proc/{q.pid}/fd')]
            except OSError:
                links = []
            if any(link.endswith('(deleted)') and '/#' in link for link in links):
                break
        time.sleep(0.2)
        q.send_signal(getattr(signal, 'SIG' + sig))
        q.communicate()
        check(q.returncode == -getattr(signal, 'SIG' + sig) and
              open('s.png').read() == 'before\n' and not leftovers(),
              f'SIG{sig}: the target untouched, no temporary left ({q.returncode})')

    # ---- what the user gave, quoted safely ---------------------------
    p = run('print', '--init', '00\x1b[31m11\x07', '-T', '1')
    check(p.returncode == 2 and one_line(p) and '\x1b' not in p.err and '\\x1b' in p.err,
          f'control bytes in an argument are escaped in the message ({p.err.strip()})')
    p = run('print', '--init', '0011', '-o', 'no/such/\x1b]0;x\x07')
    check(p.returncode == 1 and one_line(p) and '\x07' not in p.err and '\\x07' in p.err,
          'control bytes in a file name are escaped')

    outside = sorted(set(os.listdir(top)) - {'w'})
    check(outside == [], f'nothing written outside the working folder ({outside})')

print(f'{len(fails)} failed' if fails else 'all passed')
sys.exit(1 if fails else 0)
