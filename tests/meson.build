# Under AddressSanitizer, fontconfig's process-long caches are not leaks.
add_test_setup('default', exclude_suites : ['long'], is_default : true,
  env : ['LSAN_OPTIONS=suppressions=' + meson.current_source_dir() / 'lsan.supp' +
         ':print_suppressions=0'])

# Suites: core (library against its oracle), cli (the commands as users run
# them), check (the paper's claims).  `meson test --suite long` holds the
# checks too slow for every run.
oracle_lib = static_library('oracle', 'oracle.c', dependencies : core_dep)
oracle_dep = declare_dependency(link_with : oracle_lib, dependencies : core_dep)

foreach t : ['kernels', 'cycle', 'init', 'line', 'line_start', 'road', 'jump', 'stepper',
             'blocked', 'tracer', 'nasch']
  exe = executable('test_' + t, 'test_' + t + '.c', dependencies : oracle_dep)
  test(t, exe, suite : 'core', timeout : 300)
endforeach

test('frames', executable('test_frames', 'test_frames.c', dependencies : [render_dep, m_dep]),
     suite : 'core')
if png_dep.found()
  test('png-frame', executable('test_png_frame', 'test_png_frame.c',
                               dependencies : [render_dep, png_dep]), suite : 'core')
endif

if add_languages('cpp', required : false, native : false)
  test('header-cpp', executable('test_header_cpp', 'test_header.cpp',
                                dependencies : render_dep), suite : 'core')
endif

if png_dep.found() and cairo_dep.found() and gif_dep.found()
  test('writer', executable('test_writer', 'test_writer.c', dependencies : [render_dep, png_dep]),
       suite : 'core')
endif

if png_dep.found()
  test('png', executable('test_png', 'test_png.c', dependencies : [oracle_dep, png_dep]),
       args : [jamscope_exe], suite : 'cli', timeout : 300)
endif

if osmesa_dep.found() and gif_dep.found() and png_dep.found()
  test_anim = executable('test_anim', 'test_anim.c', dependencies : [png_dep, gif_dep, oracle_dep])
  test('animate', test_anim, args : [jamscope_exe], suite : 'cli', timeout : 300)
  test('animate-views', find_program('python3'),
       args : [files('test_anim_views.py'), jamscope_exe], suite : 'cli', timeout : 300)
  # EGL's driver is dlopen'ed and unloaded: LeakSanitizer cannot name what
  # it keeps, so leak checking is off for this one test.
  test('animate-egl', test_anim, args : [jamscope_exe, 'egl'], suite : 'cli', timeout : 300,
       env : ['ASAN_OPTIONS=detect_leaks=0'])
endif

python = find_program('python3')
if osmesa_dep.found() and gif_dep.found() and png_dep.found() and video_found
  # MP4 and WebM decoded by FFmpeg's libraries, apart from the writer.
  video_check = executable('video_check', 'video_check.c', dependencies : video_deps + [png_dep])
  test('video', python, args : [files('test_video.py'), jamscope_exe, video_check],
       suite : 'cli', timeout : 300)
endif
nm = find_program('nm', required : false)
if nm.found()
  test('symbols', python, args : [files('check_symbols.py'), nm.full_path(), jam_core],
       suite : 'core')
  test('symbols-render', python,
       args : [files('check_symbols.py'), nm.full_path(), jam_render], suite : 'core')
endif

cli = files('cli.py')
golden = meson.current_source_dir() / 'golden'

# The paper's figures, byte for byte.
foreach fig : [['slow', '0011011100010', 'fig-1d-ex-a'],
               ['slow', '1011011100110', 'fig-1d-ex-b'],
               ['speedy', '0011011100010', 'fig-1d-ex-speedy-a'],
               ['speedy', '1011011100110', 'fig-1d-ex-speedy-b']]
  test(fig[2], python, suite : 'cli',
       args : [cli, jamscope_exe, '--stdout', golden / fig[2] + '.txt', '--',
               'print', '--model', fig[0], '--init', fig[1], '--steps', '7'])
endforeach

test('stats', python, args : [files('test_stats.py'), jamscope_exe], suite : 'cli')
# The paper's rules on many words, from an independent script (tests/golden/).
test('goldens', python, args : [files('test_goldens.py'), jamscope_exe, golden], suite : 'cli')
# The random models: rule 184 at V = 1, p = 0; the literature's exact results.
if cairo_dep.found()
  test('random', python, args : [files('test_random.py'), jamscope_exe], suite : 'cli',
       timeout : 300)
  test('open', python, args : [files('test_open.py'), jamscope_exe], suite : 'cli',
       timeout : 300)
endif
mpirun = find_program('mpirun', required : false)
test('mpi', python, suite : 'cli', timeout : 300,
     args : [files('test_mpi.py'), jamscope_exe, mpi_dep.found() and mpirun.found() ? 'yes' : 'no']
            + (mpirun.found() ? [mpirun.full_path()] : []))
test('sweep-parts', python, args : [files('test_sweep_parts.py'), jamscope_exe], suite : 'cli',
     timeout : 300)
test('install', python, args : [files('test_install.py'), meson.project_build_root(),
                               meson.project_source_root(), get_option('b_sanitize')],
     suite : 'core', timeout : 300, is_parallel : false)
if cairo_dep.found()
  test('labels', python, args : [files('test_labels.py'), jamscope_exe], suite : 'cli')
endif
test('hostile', python, args : [files('test_hostile.py'), jamscope_exe], suite : 'cli',
     timeout : 300)
test('outputs', python, args : [files('test_outputs.py'), jamscope_exe], suite : 'cli',
     timeout : 300)
test('readme', python, args : [files('test_readme.py'), meson.project_source_root(),
                              jamscope_exe], suite : 'cli')
# Pattern files in and out; bgolly (Debian's golly) runs what print writes.
test('patterns', python, args : [files('test_patterns.py'), jamscope_exe], suite : 'cli',
     timeout : 300)
bgolly = find_program('bgolly', required : false)
test('patterns-bgolly', python, suite : 'cli', timeout : 300,
     args : [files('test_patterns.py'), jamscope_exe, bgolly.found() ? bgolly.full_path() : ''])
if cairo_dep.found()
  test('figures', python, args : [files('test_figures.py'), jamscope_exe], suite : 'cli',
       timeout : 300)
endif

# Usage that works.
ok_cases = {
  'version' : [['--stdout-re', '^jamscope \\d+\\.\\d+\\.\\d+$'], ['--version']],
  'help' : [['--stdout-re', 'commands:'], ['--help']],
  'print-help' : [['--stdout-re=--init SPEC'], ['print', '--help']],
  'stats-help' : [['--stdout-re', 'hole_clusters'], ['stats', '--help']],
  'check-help' : [['--stdout-re=--max-n'], ['check', '--help']],
  'report-help' : [['--stdout-re=--no-random'], ['report', '--help']],
  'print-pattern' : [['--stdout-re', '^011011011  t=0$', '--stdout-re', '^110110110  t=1$'],
                     ['print', '--init', 'pattern:011', '-N', '9', '--steps', '1']],
  'print-jam-wrap' : [['--stdout-re', '^1000011  t=0$'],
                      ['print', '--init', 'jam:m=3,at=5', '-N', '7']],
  'line-print' : [['--stdout-re', '^00101001010010100101001010  t=0$',
                    '--stdout-re', '^10010100101001010010100101  t=1$'],
                   ['print', '--lattice', 'line', '--window', '-5:20', '--init',
                    'sturmian:rho=0.4', '--steps', '1']],
  'line-far' : [['--stdout-re', '^0+  t=0\n0+  t=1$'],
                ['print', '--lattice', 'line', '--window', '1000000000000:1000000000009',
                 '--init', 'jam:m=5', '--steps', '1']],
  'line-stats-tags' : [['--stdout-re', '^t,density,velocity,free,clusters,hole_clusters,m,moves,longest_cluster,longest_hole_cluster,tag_left,tag_right,tag_velocity$',
                        '--stdout-re', '^0,.*,0,2,1$', '--stdout-re', '^1,.*,1,2,0$',
                        '--stdout-re', '^# cycle_search=not on the unbounded line$'],
                       ['stats', '--lattice', 'line', '--window', '0:3', '--init', '1011',
                        '--steps', '1', '--tag', '0,2']],
  'line-halves' : [['--stdout-re', '^111111111100000000  t=0$'],
                   ['print', '--lattice', 'line', '--window', '-10:7', '--init',
                    'halves:left=pattern:1,right=pattern:0']],
  'tracer-example-5-3' : [['--stdout-re', '^01111011  t=0  y=0  S=0$',
                           '--stdout-re', '^01111011  t=8  y=4  S=12$',
                           '--stdout-re', '^10110111  t=12  y=3  S=19$'],
                          ['print', '--init', '01111011', '--tracer', 'forward', '--steps', '12']],
  'tracer-speed-5-3' : [['--stdout-re', '^# tracer_speed_exact=5/3$',
                         '--stdout-re', '^# tracer_speed=1.66666666667$',
                         '--stdout-re', '^t,.*,tracer_x,tracer_s,tracer_v$'],
                        ['stats', '--init', '01111011', '--tracer', 'forward', '--steps', '3']],
  'tracer-speed-1' : [['--stdout-re', '^# tracer_speed_exact=1/1$'],
                      ['stats', '--init', '01011111', '--tracer', 'forward']],
  'tracer-backward' : [['--stdout-re', '^# tracer_speed_exact=-7/6$',
                        '--stdout-re', '^# tracer_predicted_exact=-7/6$',
                        '--stdout-re', '^# tracer2_speed_exact=1/1$'],
                       ['stats', '--init', '0011011100010', '--tracer', 'backward@4',
                        '--tracer', 'forward@1']],
  'tracer-line' : [['--stdout-re', '^10001000100  t=0  y=-3  S=0$', '--stdout-re', '^01000100010  t=1  y=-1  S=2$'],
                   ['print', '--lattice', 'line', '--window', '-5:5', '--init', 'pattern:0001',
                    '--tracer', 'forward@-3', '--steps', '1']],
  'road-print-blocked' : [['--stdout-re', '^11111111/01010101/00000000  t=0$',
                           '--stdout-re', '^11111111/10101010/00000000  t=1$'],
                          ['print', '--model', 'road2d', '--init', 'blocked:k=1', '-N', '8',
                           '-K', '3', '--steps', '1']],
  'road-print-literal' : [['--stdout-re', '^1101/0000/0000  t=0$',
                           '--stdout-re', '^0010/1001/0000  t=1$',
                           '--stdout-re', '^0001/0100/0001  t=2$'],
                          ['print', '--model', 'road2d', '--init', '1101/0000/0000', '--steps', '2']],
  'road-stats-xk' : [['--stdout-re', '^t,density,velocity,free,clusters,hole_clusters,m,moves,longest_cluster,longest_hole_cluster,lane_left,lane_right,row0_density,row0_velocity,row1_density,row1_velocity,row2_density,row2_velocity,row3_density,row3_velocity$',
                      '--stdout-re', '^# period=2$', '--stdout-re', '^# final_velocity_exact=1/5$',
                      '--stdout-re', '^# prediction=upper bound \\(Theorem 2D-th\\)$'],
                     ['stats', '--model', 'road2d', '--init', 'blocked:k=2', '-N', '10', '-K', '4']],
  'road-one-row' : [['--stdout-re', '^0010111010001  t=1$'],
                    ['print', '--model', 'road2d', '--init', '0011011100010', '--steps', '1']],
  'road-no-lanes' : [['--stdout-re', '^111/000  t=1$'],
                     ['print', '--model', 'road2d', '--lane-change', 'none', '--init', '111/000', '--steps', '1']],
  'line-last-step-velocity' : [['--stdout-re', '^1,1,0,0,1,0,4,0,4,0$'],
                              ['stats', '--lattice', 'line', '--window', '0:3', '--init', 'jam:m=6', '--steps', '1']],
  'print-start' : [['--stdout-re', '^0010101010101  t=5\n1001010101010  t=6\n0100101010101  t=7$'],
                   ['print', '--init', '0011011100010', '--start', '5', '--steps', '2']],
  'print-start-huge' : [['--stdout-re', '^1001010101010  t=1000000000005$'],
                        ['print', '--init', '0011011100010', '--start', '1000000000005']],
  'print-dual' : [['--stdout-re', '^0110  t=0\n1010  t=1$'],
                  ['print', '--dual', '--init', '0110', '--steps', '1']],
}
foreach name, c : ok_cases
  test(name, python, args : [cli, jamscope_exe] + c[0] + ['--'] + c[1], suite : 'cli')
endforeach

# Bad input: one clear line on stderr and exit 2, one test each.
bad_cases = {
  'bad-literal-char' : ['invalid character .a. at position 3', ['print', '--init', '01a1']],
  'bad-n-zero' : ['-N: the ring needs at least one site', ['print', '--init', 'jam:m=1', '-N', '0']],
  'bad-n-text' : ['-N: .x12. is not a non-negative integer', ['print', '--init', 'jam:m=1', '-N', 'x12']],
  'bad-density-high' : ['rho=1.5 is outside \\[0, 1\\]', ['print', '--init', 'random:rho=1.5,seed=1', '-N', '10']],
  'bad-density-negative' : ['outside \\[0, 1\\]', ['stats', '--init', 'random:rho=-0.2', '-N', '10']],
  'bad-m-above-n' : ['m=20 exceeds N=10', ['print', '--init', 'random:m=20,seed=1', '-N', '10']],
  'bad-jam-above-n' : ['m=11 exceeds N=10', ['print', '--init', 'jam:m=11', '-N', '10']],
  'bad-steps-negative' : ['--steps: .-3. is not a non-negative integer', ['print', '--init', '0101', '--steps', '-3']],
  'bad-steps-text' : ['--steps: .ten. is not', ['stats', '--init', '0101', '--steps', 'ten']],
  'bad-steps-huge' : ['--steps: .* is too large', ['print', '--init', '0101', '--steps', '99999999999999999999999']],
  'bad-model' : ['unknown model .fast.', ['print', '--model', 'fast', '--init', '0101']],
  'bad-option' : ['unknown option .--frobnicate.', ['print', '--frobnicate', '--init', '0101']],
  'bad-short-option' : ['unknown option .-z.', ['stats', '-z', '--init', '0101']],
  'bad-missing-value' : ['needs a value', ['print', '--init']],
  'bad-command' : ['frob: unknown command', ['frob']],
  'bad-no-init' : ['--init: an initial configuration is required', ['print', '--steps', '3']],
  'bad-generator' : ['unknown generator .wave.', ['print', '--init', 'wave:m=2', '-N', '10']],
  'bad-literal-length' : ['literal has 4 sites but -N is 6', ['print', '--init', '0101', '-N', '6']],
  'bad-n-too-large-memory' : ['more than this machine.s .* of memory', ['print', '--init', 'random:rho=0.5', '-N', '1000000000000']],
  'bad-n-too-large-ring' : ['exceeds the largest ring', ['stats', '--init', 'jam:m=1', '-N', '999999999999999999']],
  'bad-format' : ['unknown format .xml.', ['stats', '--format', 'xml', '--init', '0101']],
  'bad-max-n' : ['--max-n: .40. is too large', ['check', '--max-n', '40']],
  'bad-window-ring' : ['--window: a window needs --lattice line', ['print', '--init', '0101', '--window', '0:3']],
  'bad-line-no-window' : ['the line needs --window A:B', ['print', '--lattice', 'line', '--init', 'pattern:01']],
  'bad-line-random-m' : ['random:m=M is not defined on the line', ['print', '--lattice', 'line', '--window', '0:9', '--init', 'random:m=3']],
  'bad-window-order' : ['--window: .5:3. ends before it starts', ['print', '--lattice', 'line', '--window', '5:3', '--init', 'pattern:01']],
  'bad-window-text' : ['--window: .a. is not an integer: invalid character .a. at position 1', ['print', '--lattice', 'line', '--window', 'a:b', '--init', 'pattern:01']],
  'bad-lattice' : ['unknown lattice .torus.', ['print', '--lattice', 'torus', '--init', '0101']],
  'bad-line-n' : ['-N: the line has no size', ['print', '--lattice', 'line', '--window', '0:9', '-N', '10', '--init', 'pattern:01']],
  'bad-tag-ring' : ['--tag: tagged particles need --lattice line', ['stats', '--init', '0101', '--tag', '1,3']],
  'bad-tag-empty' : ['--tag: site 1 holds no particle at t=0', ['stats', '--lattice', 'line', '--window', '0:3', '--init', '1011', '--tag', '1,2']],
  'bad-sturmian' : ['sturmian: rho=R is required', ['print', '--lattice', 'line', '--window', '0:3', '--init', 'sturmian:phase=1']],
  'bad-tracer-one-particle' : ['--tracer: a tracer needs at least two particles on the ring .m=1.', ['print', '--init', '0100', '--tracer', 'forward']],
  'bad-tracer-site' : ['--tracer: site 9 is not on the ring of N=4', ['print', '--init', '0110', '--tracer', 'backward@9']],
  'bad-tracer-negative' : ['--tracer: site -1 is not on the ring', ['stats', '--init', '0110', '--tracer', 'forward@-1']],
  'bad-tracer-direction' : ['expected forward or backward', ['print', '--init', '0110', '--tracer', 'sideways']],
  'bad-tracer-many' : ['at most 8 tracers', ['print', '--init', '0110', '--tracer', 'forward', '--tracer', 'forward', '--tracer', 'forward', '--tracer', 'forward', '--tracer', 'forward', '--tracer', 'forward', '--tracer', 'forward', '--tracer', 'forward', '--tracer', 'forward']],
  'bad-k-no-road' : ['-K: rows need --model road2d', ['print', '--init', '0101', '-K', '3']],
  'bad-road-line' : ['road2d is a ring road', ['print', '--model', 'road2d', '--lattice', 'line', '--window', '0:3', '--init', 'pattern:01']],
  'bad-road-tracer' : ['--tracer: tracers follow the 1D models', ['print', '--model', 'road2d', '--init', '11/00', '--tracer', 'forward']],
  'bad-road-ragged' : ['the rows must all be of one length', ['print', '--model', 'road2d', '--init', '101/11']],
  'bad-road-size' : ['needs the road.s size', ['print', '--model', 'road2d', '--init', 'random:rho=0.3', '-N', '10']],
  'bad-road-rows' : ['unknown rows .twisted.', ['print', '--model', 'road2d', '--rows', 'twisted', '--init', '11/00']],
  'bad-road-lanes' : ['unknown rule .sideways.', ['print', '--model', 'road2d', '--lane-change', 'sideways', '--init', '11/00']],
  'bad-road-blocked' : ['blocked: k=3 needs at least 4 rows', ['print', '--model', 'road2d', '--init', 'blocked:k=3', '-N', '8', '-K', '3']],
  'bad-road-k-zero' : ['-K: the road needs at least one row', ['print', '--model', 'road2d', '-K', '0', '--init', 'pattern:01', '-N', '4']],
  'bad-start-stats' : ['--start: stats runs from t = 0', ['stats', '--init', '0101', '--start', '3']],
  'bad-start-road' : ['--start: the road runs from t = 0', ['print', '--model', 'road2d', '--init', '11/00', '--start', '3']],
  'bad-start-line' : ['--start: the window.s light cone at this step is more than 2.26 sites', ['print', '--lattice', 'line', '--window', '0:3', '--init', 'random:rho=0.5', '--start', '100000000']],
  'bad-start-line-tracer' : ['--start: tracers and tagged particles follow the line from t = 0', ['print', '--lattice', 'line', '--window', '0:3', '--init', '0101', '--tracer', 'forward', '--start', '3']],
  'bad-extra-arg' : ['unexpected argument .stray.', ['print', '--init', '0101', 'stray']],
}
foreach name, c : bad_cases
  test(name, python, suite : 'cli',
       args : [cli, jamscope_exe, '--exit', '2', '--stderr-re', c[0], '--'] + c[1])
endforeach

# Failures while working: exit 1, one line.
test('fail-disk-full', python, suite : 'cli',
     args : [cli, jamscope_exe, '--exit', '1', '--redirect', '/dev/full',
             '--stderr-re', 'stdout: write failed: No space left on device', '--',
             'print', '--init', 'random:rho=0.5', '-N', '5000', '--steps', '100'])
test('fail-output-folder', python, suite : 'cli',
     args : [cli, jamscope_exe, '--exit', '1', '--stderr-re', 'cannot create a file here',
             '--', 'stats', '--init', '0101', '-o', '/nonexistent-folder/x.csv'])

# The paper's claims: exhaustive up to N = 16 plus random rings; the known
# contradictions are reported and do not fail the command.
test('check', python, suite : 'check', timeout : 600,
     args : [cli, jamscope_exe,
             '--stdout-re', '^slow: transient <= min\\(m, N-m\\) .* N=1\\.\\.16 .* holds$',
             '--stdout-re', '^speedy: velocity = N/m - 1 at every step .* holds$',
             '--stdout-re', 'contradicted \\(N=5 m=2 11000: transient 1 = m - 1, the paper says 2\\)',
             '--stdout-re', '^slow: longest transient = min\\(m, N-m\\) - 1 .* holds$',
             '--stdout-re', '^line: regular X, v -> .* holds \\(on 120 inputs that move .*the longest transient [1-9][0-9]+ steps',
             '--stdout-re', '^line: rho = 1/2, tagged velocity -> 1 .* holds \\(on 12 inputs that are not periodic and move .* from t = [1-9][0-9]+ at the latest',
             '--stdout-re', 'contradicted \\(1011, tags at 0,2: velocity 1 -> 0 at t=0..1\\) \\(clear: 10111, tags at 0,3: velocity 1/2 -> 0 -> 1/2 -> 1 ',
             '--stdout-re', '^road2d moving: T\\* = T mirrored in x and y, K >= 3 .* confirmed$',
             '--stdout-re', '^tracer: forward speed 1 for rho <= 1/2 .* N=4\\.\\.14 .* holds$',
             '--stdout-re', '^tracer: backward speed -max\\(1, 1/rho - 1\\) .* holds$',
             '--stdout-re', '^tracer: N=8: .* confirmed \\(speeds 1/1 and 5/3',
             '--stdout-re', '^road2d: particles conserved, one per site .* holds$',
             '--stdout-re', '^road2d: X_k period 2, v = 1/\\(2k\\+1\\) .* holds$',
             '--stdout-re', '^road2d: T\\* = T mirrored in x and y, K = 2 .* confirmed$',
             '--stdout-re', '^road2d: T\\* = T mirrored in x and y, K >= 3 .* contradicted',
             '--', 'check'])
test('check-verdicts', python, suite : 'check', timeout : 600,
     args : [files('test_check.py'), jamscope_exe, files('check-verdicts.txt')])
if cairo_dep.found()
  test('figure-options', python, suite : 'cli', timeout : 300,
       args : [files('test_figure_options.py'), jamscope_exe])
  test('report', python, suite : 'check', timeout : 600,
       args : [files('test_report.py'), jamscope_exe, files('check-verdicts.txt')])
endif
test('mutation', python, suite : 'long', timeout : 7200, is_parallel : false,
     args : [files('mutate.py'), meson.project_source_root()])
# Each row of check that holds turned by a deliberately broken rule (a
# scratch build of its own; about two minutes).
test('check-refutes', python, suite : 'check', timeout : 3600,
     args : [files('check_refutes.py'), meson.project_source_root()])
test('check-n20', python, suite : 'check', timeout : 600,
     args : [cli, jamscope_exe, '--stdout-re', 'N=1\\.\\.20 ', '--',
             'check', '--max-n', '20', '--seed', '7', '--no-random'])
test('open-long', python, suite : 'long', timeout : 3600,
     args : [files('test_open_long.py'), jamscope_exe])
test('check-n24', python, suite : 'long', timeout : 7200,
     args : [cli, jamscope_exe, '--stdout-re', 'N=1\\.\\.24 ', '--',
             'check', '--max-n', '24', '--seed', '11'])

# The default run (above) leaves out the long suite: meson test --setup long.
add_test_setup('long',
  env : ['LSAN_OPTIONS=suppressions=' + meson.current_source_dir() / 'lsan.supp' +
         ':print_suppressions=0'])

# The gallery (gallery/README.md), rendered twice and checked entry by
# entry, with the committed images compared by their decoded pixels.
if cairo_dep.found() and osmesa_dep.found() and gif_dep.found() and png_dep.found()
  image_pixels = executable('image_pixels', 'image_pixels.c',
                            dependencies : [png_dep, gif_dep])
  test('threads', python, suite : 'cli', timeout : 300,
       args : [files('test_threads.py'), jamscope_exe, image_pixels])
  test('gallery', python, suite : 'gallery', timeout : 600,
       args : [files('test_gallery.py'), jamscope_exe, image_pixels,
               meson.project_source_root() / 'gallery' / 'README.md', golden])
endif

# The report and the gallery as web pages in Debian's Chromium (selenium
# and chromedriver, run by the Debian Python that sees python3-selenium;
# skipped where they are missing).
web_python = import('python').find_installation(required : false)
if cairo_dep.found() and web_python.found()
  test('web', web_python, suite : 'gallery', timeout : 600,
       args : [files('test_web.py'), jamscope_exe,
               meson.project_source_root() / 'gallery' / 'README.md',
               files('paper-labels.txt'), files('check-verdicts.txt')])
endif

# The gallery's spec: commands, errors that name the line and column.
specs = meson.current_source_dir() / 'gallery-specs'
spec_out = meson.current_build_dir() / 'gallery-spec-out'
test('gallery-spec-good', python, suite : 'cli',
     args : [cli, jamscope_exe, '--stdout-re', '^  ok.txt +[0-9.]+ s$',
             '--stdout-re', '^gallery: 1 files in ', '--',
             'gallery', '-o', spec_out, specs / 'good.md'])
gallery_bad = {
  'bad-quote' : 'bad-quote.md:4:23: character .". is not allowed',
  'bad-no-output' : 'bad-no-output.md:2:1: every command writes one file: add -o NAME',
  'bad-image' : 'bad-image.md:1:1: images/missing.png is not written by any command',
  'bad-unclosed' : 'bad-unclosed.md:2:1: this code block is never closed',
  'bad-command' : 'bad-command.md:4: broken.txt: --init: invalid character .a. at position 3',
  'bad-output-path' : 'bad-output-path.md:2:1: the output name is a plain file name',
  'bad-duplicate' : 'bad-duplicate.md:3:1: another command already writes this file',
  'bad-index' : 'bad-index.md:2:1: index.html is the gallery.s own page',
}
foreach name, re : gallery_bad
  test('gallery-spec-' + name, python, suite : 'cli',
       args : [cli, jamscope_exe, '--exit', '2', '--stderr-re', re, '--',
               'gallery', '-o', spec_out, specs / name + '.md'])
endforeach
test('gallery-no-spec', python, suite : 'cli',
     args : [cli, jamscope_exe, '--exit', '2', '--stderr-re', 'give the gallery.s README', '--',
             'gallery', '-o', spec_out])

# The reliability catalogue (tests/test_catalogue.py holds the table): one
# test per row; the rows that need gigabytes are in the long suite.
catalogue = files('test_catalogue.py')
foreach suite : ['cli', 'long']
  list = run_command(python, catalogue, '--list', suite == 'long' ? ['--long'] : [],
                     check : true).stdout().strip().split('\n')
  foreach name : list
    if name != ''
      test('catalogue-' + name, python, args : [catalogue, jamscope_exe, name], suite : suite,
           timeout : 300)
    endif
  endforeach
endforeach
subdir('fuzz')

# One end-to-end run under valgrind: no errors, no leaks (the sanitizer
# builds skip it: the two do not mix).
valgrind = find_program('valgrind', required : false)
if valgrind.found() and get_option('b_sanitize') == 'none' and png_dep.found()
  test('valgrind-diagram', valgrind, suite : 'cli', timeout : 300,
       args : ['-q', '--error-exitcode=1', '--leak-check=full',
               '--errors-for-leak-kinds=definite,indirect',
               '--show-leak-kinds=definite,indirect', jamscope_exe, 'diagram',
               '--init', 'random:rho=0.4,seed=3', '-N', '300', '--steps', '200', '--style',
               'flow', '--tracer', 'forward@3', '--scale', '2',
               '-o', meson.current_build_dir() / 'valgrind-diagram.png'])
endif
