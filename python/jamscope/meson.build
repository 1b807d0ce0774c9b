# The extension and the package's Python files land together in
# build/python/jamscope, so PYTHONPATH=build/python imports the built tree.
ext_sources = files('../ext/args.c', '../ext/arrays.c', '../ext/claims.c', '../ext/diagram.c',
                    '../ext/figure.c', '../ext/module.c', '../ext/output.c', '../ext/random.c', '../ext/sim.c', '../ext/stats.c',
                    '../ext/open_sweep.c', '../ext/sweep.c')
jamscope_ext = py.extension_module('_jamscope', ext_sources, version_h,
  dependencies : [py_dep, core_dep, render_dep, threads_dep],
  # numpy's C API is a table of void pointers cast to functions, which ISO
  # C forbids (and POSIX requires to work): -Wpedantic is off for it.
  c_args : ['-I' + numpy_inc, '-Wno-pedantic'],
  # The static libraries' symbols stay inside the extension.
  link_args : cc.get_supported_link_arguments('-Wl,--exclude-libs,ALL'),
  install : true, subdir : 'jamscope')
py_sources = ['__init__.py', '__init__.pyi', '_results.py', 'py.typed']
py.install_sources(py_sources, subdir : 'jamscope')
foreach f : py_sources
  configure_file(input : f, output : f, copy : true)
endforeach
python_tree = meson.current_build_dir() / '..'
