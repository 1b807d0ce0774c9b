# Benchmarks print figures; they are built, not registered as tests.
# Run them with: meson compile -C build bench
bench_step = executable('bench_step', 'bench_step.c',
  include_directories : include_directories('../tests'),
  dependencies : oracle_dep)

run_target('bench', command : [bench_step])
