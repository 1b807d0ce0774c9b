# The Python package (jamscope): a C extension over the library, built
# with meson's python module; `pip install .` builds it through
# meson-python (pyproject.toml) with -Dwheel=true.
pymod = import('python')
py = pymod.find_installation(required : get_option('python'), modules : ['numpy'])
py_dep = py.found() ? py.dependency(required : get_option('python')) : disabler()
if py.found() and py_dep.found()
  numpy_inc = run_command(py, '-c', 'import numpy; print(numpy.get_include())',
                          check : true).stdout().strip()
  subdir('jamscope')
endif
