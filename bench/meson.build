# Benchmarks print figures; they are built, not registered as tests.
# Run them all with: meson compile -C build bench (about ten minutes), or
# one at a time with the bench-* targets below.
bench_step = executable('bench_step', 'bench_step.c',
  include_directories : include_directories('../tests'),
  dependencies : oracle_dep)

run_target('bench-step', command : [bench_step])

bench_nasch = executable('bench_nasch', 'bench_nasch.c',
  include_directories : include_directories('../tests'),
  dependencies : oracle_dep)
run_target('bench-nasch', command : [bench_nasch])
run_target('bench-nasch-sweep', command : [find_program('bench_nasch_sweep.sh'), jamscope_exe])

bench_open = executable('bench_open', 'bench_open.c', dependencies : core_dep)
run_target('bench-open', command : [bench_open])

bench_summary = executable('bench_summary', 'bench_summary.c', dependencies : core_dep)
run_target('bench-summary', command : [bench_summary])
bench_stats = executable('bench_stats', 'bench_stats.c', dependencies : core_dep)
run_target('bench-stats', command : [bench_stats])
if png_dep.found()
  bench_stream = executable('bench_stream', 'bench_stream.c', dependencies : core_dep)
  run_target('bench-stream', command : [bench_stream, jamscope_exe])
endif
run_target('bench-line-start', command : [find_program('bench_line_start.sh'), jamscope_exe])

if png_dep.found()
  zlib_dep = dependency('zlib')
  bench_png = executable('bench_png', 'bench_png.c',
    include_directories : include_directories('../render'),
    dependencies : [render_dep, png_dep, zlib_dep])
  run_target('bench-png', command : [bench_png])
endif

run_target('bench-styles', command : [find_program('bench_styles.sh'), jamscope_exe])
run_target('bench-figures', command : [find_program('bench_figures.sh'), jamscope_exe])
run_target('bench-video', command : [find_program('bench_video.sh'), jamscope_exe])

if osmesa_dep.found() and gif_dep.found() and png_dep.found()
  bench_anim = executable('bench_anim', 'bench_anim.c',
    dependencies : [render_dep, png_dep, gif_dep])
  run_target('bench-anim', command : [bench_anim])
endif

run_target('bench-memory', command : [find_program('bench_memory.sh'), jamscope_exe,
                                      meson.project_source_root() / 'gallery' / 'README.md'])

mpirun_bench = find_program('mpirun', required : false)
run_target('bench-sweep-parts', command : [find_program('bench_sweep_parts.sh'), jamscope_exe]
           + (mpi_dep.found() and mpirun_bench.found() ? [mpirun_bench.full_path()] : []))

# Everything above, in one run.
bench_env = {'BENCH_STEP' : bench_step.full_path(), 'BENCH_SUMMARY' : bench_summary.full_path(),
             'BENCH_STATS' : bench_stats.full_path(),
             'BENCH_NASCH' : bench_nasch.full_path()}
if png_dep.found()
  bench_env += {'BENCH_STREAM' : bench_stream.full_path(), 'BENCH_PNG' : bench_png.full_path()}
  if osmesa_dep.found() and gif_dep.found()
    bench_env += {'BENCH_ANIM' : bench_anim.full_path()}
  endif
endif
bench_all_deps = [bench_step, bench_summary, bench_nasch]
if png_dep.found()
  bench_all_deps += [bench_stream, bench_png]
  if osmesa_dep.found() and gif_dep.found()
    bench_all_deps += bench_anim
  endif
endif
run_target('bench', command : [find_program('bench_all.sh'), jamscope_exe,
                               meson.project_source_root() / 'gallery' / 'README.md'],
           env : bench_env, depends : bench_all_deps)

# Python's Sim.diagram against the CLI and numpy (bench_python.py).
if have_python
  run_target('bench-python', command : [py, files('bench_python.py'), jamscope_exe],
             env : ['PYTHONPATH=' + meson.project_build_root() / 'python'])
endif
