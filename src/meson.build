# The core: plain C11, libc and libm only, no render dependency.
core_sources = files(
  'batch.c',
  'blocked.c',
  'claims.c',
  'cycle.c',
  'init_spec.c',
  'isa.c',
  'jump.c',
  'memory.c',
  'parse.c',
  'pattern_text.c',
  'line.c',
  'line_start.c',
  'model.c',
  'nasch.c',
  'observe.c',
  'orbit.c',
  'ring.c',
  'road.c',
  'road_cycle.c',
  'road_init.c',
  'share.c',
  'sim.c',
  'sim_label.c',
  'sim_line.c',
  'sim_open.c',
  'sim_ring.c',
  'sim_road.c',
  'slow.c',
  'speedy.c',
  'stepper.c',
  'splitmix.c',
  'status.c',
  'sweep.c',
  'sweep_grid.c',
  'tracer.c',
)

# The public headers live in include/jamscope/ (installed there); the
# private ones beside the sources.
core_inc = include_directories('.', '..', '../include/jamscope', '../include')

# POSIX threads for the stepper (part of libc in glibc 2.34 and later).
core_threads = dependency('threads')

# The installed library, shared and static; jamscope itself links the
# static one.  The shared one exports exactly what the public headers
# declare (a version script made from them), nothing private.
export_map = files('../tools/export_map.py')
# (The map is made at build time, so the flag is not tried at configure
# time with it: GNU ld, gold, lld and mold all take it.)
version_script = cc.get_linker_id() in ['ld.bfd', 'ld.gold', 'ld.lld', 'ld.mold']
core_map = custom_target('libjamscope.map', output : 'libjamscope.map',
  input : files('../include/jamscope/jamscope.h', '../include/jamscope/jamscope_claims.h'),
  command : [find_program('python3'), export_map, '@OUTPUT@', '@INPUT@'])
jam_core_both = both_libraries('jamscope', core_sources, version_h,
  include_directories : core_inc,
  dependencies : [m_dep, core_threads],
  version : meson.project_version(), soversion : lib_soversion,
  link_args : version_script ? ['-Wl,--version-script=' + core_map.full_path()] : [],
  link_depends : core_map,
  install : install_all)
jam_core = jam_core_both.get_static_lib()

core_dep = declare_dependency(
  link_with : jam_core,
  include_directories : core_inc,
  dependencies : [m_dep, core_threads])
