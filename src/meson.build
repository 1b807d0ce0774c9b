# The core: plain C11, libc and libm only, no render dependency.
core_sources = files(
  'blocked.c',
  'cycle.c',
  'init_spec.c',
  'isa.c',
  'jump.c',
  'parse.c',
  'line.c',
  'model.c',
  'observe.c',
  'orbit.c',
  'ring.c',
  'road.c',
  'road_cycle.c',
  'road_init.c',
  'sim.c',
  'slow.c',
  'speedy.c',
  'stepper.c',
  'splitmix.c',
  'status.c',
  'sweep.c',
  'tracer.c',
)

core_inc = include_directories('.', '..')

# POSIX threads for the stepper (part of libc in glibc 2.34 and later).
core_threads = dependency('threads')

jam_core = static_library('jamscope', core_sources, version_h,
  include_directories : core_inc,
  dependencies : [m_dep, core_threads],
  install : false)

core_dep = declare_dependency(
  link_with : jam_core,
  include_directories : core_inc,
  dependencies : [m_dep, core_threads])
