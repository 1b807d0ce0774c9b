project('jamscope', 'c',
  version : '0.1.0',
  license : 'MIT',
  meson_version : '>=0.63',
  default_options : [
    'c_std=c11',
    'warning_level=3',
    'buildtype=release',
    'b_ndebug=if-release',
  ])

cc = meson.get_compiler('c')
add_project_arguments(cc.get_supported_arguments([
  '-Wshadow', '-Wstrict-prototypes', '-Wmissing-prototypes', '-Wundef',
  '-Wno-overlength-strings',
]), language : 'c')
# POSIX (getopt_long, sigaction, mkstemp) for the CLI; the core uses C11 only.
add_project_arguments('-D_POSIX_C_SOURCE=200809L', '-D_DEFAULT_SOURCE',
  language : 'c')

m_dep = cc.find_library('m', required : false)
# `pip install .` (-Dwheel=true) installs the Python package alone.
install_all = not get_option('wheel')
# The libraries' ABI: bumped when an installed header's promise changes.
lib_soversion = '0'

conf = configuration_data()
conf.set_quoted('JAM_VERSION', meson.project_version())
version_h = configure_file(output : 'jam_version.h', configuration : conf)

# A fuzzing build instruments everything the targets reach.
if get_option('fuzz').enabled()
  add_project_arguments('-fsanitize=fuzzer-no-link', language : 'c')
endif

subdir('include/jamscope')
subdir('src')
subdir('render')
subdir('src/cli')

# MPI sweeps (-Dmpi=enabled): OpenMPI from Debian, through meson's mpi
# dependency.
mpi_dep = dependency('mpi', language : 'c', required : get_option('mpi'))

cfg = configuration_data()
cfg.set10('JAM_HAS_MPI', mpi_dep.found())
cfg.set10('JAM_HAS_PNG', png_dep.found())
cfg.set10('JAM_HAS_CAIRO', cairo_dep.found())
cfg.set10('JAM_HAS_OSMESA', osmesa_dep.found() and cairo_dep.found())
cfg.set10('JAM_HAS_GIF', gif_dep.found())
cfg.set10('JAM_HAS_VIDEO', video_found)
cfg.set10('JAM_HAS_EGL', egl_dep.found() and osmesa_dep.found() and cairo_dep.found())
config_h = configure_file(output : 'jam_config.h', configuration : cfg)

threads_dep = dependency('threads')
# The front end as a library of its own, for the program and for the fuzz
# target over whole command lines.
cli_lib = static_library('jamscope_cli', cli_sources, version_h, config_h,
  dependencies : [core_dep, render_dep, threads_dep, mpi_dep])
cli_dep = declare_dependency(link_with : cli_lib,
  include_directories : include_directories('src/cli'),
  dependencies : [core_dep, render_dep, threads_dep, mpi_dep])
jamscope_exe = executable('jamscope', 'src/cli/main.c', dependencies : cli_dep,
  install : install_all)

# The Python package, over the same static libraries.
subdir('python')

# What `meson install` puts in place besides bin/jamscope (the libraries
# are installed by their own targets): the headers, the pkg-config files,
# the man page and bash's completion.
if install_all
  install_headers('include/jamscope/jamscope.h', 'include/jamscope/jamscope_claims.h',
                  'include/jamscope/jamscope_render.h', public_version_h,
                  subdir : 'jamscope')
  pkg = import('pkgconfig')
  pkg.generate(jam_core_both,
    name : 'jamscope', filebase : 'jamscope',
    description : 'the traffic models of M. Blank (2000), simulated exactly: the jamscope core')
  pkg.generate(jam_render_shared,
    name : 'jamscope-render', filebase : 'jamscope-render',
    requires : ['jamscope'],
    description : 'jamscope sinks: PNG diagrams, cairo figures, OpenGL animations, GIFs')
  # The man page is made from the commands' own --help, so it is never out
  # of date.
  custom_target('manpage', output : 'jamscope.1',
    command : [find_program('python3'), files('tools/make_manpage.py'), jamscope_exe,
               '@OUTPUT@', meson.project_version()],
    install : true, install_dir : get_option('mandir') / 'man1', build_by_default : true)
  install_data('LICENSE', install_dir : get_option('datadir') / 'doc' / 'jamscope')
  install_data('doc/jamscope.bash-completion', rename : 'jamscope',
               install_dir : get_option('datadir') / 'bash-completion' / 'completions')
endif

if install_all
  subdir('tests')
  subdir('bench')
endif

summary({
  'PNG diagrams (libpng)' : png_dep.found(),
  'figures (cairo)' : cairo_dep.found(),
  'animations (OSMesa)' : osmesa_dep.found() and cairo_dep.found(),
  'GIF (giflib)' : gif_dep.found(),
  'EGL backend' : egl_dep.found(),
  'MPI sweeps' : mpi_dep.found(),
  'buildtype' : get_option('buildtype'),
  'sanitizers' : get_option('b_sanitize'),
}, section : 'jamscope')

# The gallery: every figure of the paper, into build/gallery; the images
# gallery/README.md shows are copied into gallery/images.
if cairo_dep.found() and osmesa_dep.found() and gif_dep.found() and png_dep.found()
  run_target('gallery', command : [jamscope_exe, 'gallery',
                                   '-o', meson.current_build_dir() / 'gallery',
                                   '--images', meson.current_source_dir() / 'gallery' / 'images',
                                   meson.current_source_dir() / 'gallery' / 'README.md'])
endif
