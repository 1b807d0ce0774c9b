# The Python package (jamscope): a C extension over the library, built
# with meson's python module; `pip install .` builds it through
# meson-python (pyproject.toml) with -Dwheel=true.
pymod = import('python')
py = pymod.find_installation(required : get_option('python'), modules : ['numpy'])
py_dep = py.found() ? py.dependency(required : get_option('python')) : disabler()
have_python = py.found() and py_dep.found()
if have_python
  numpy_inc = run_command(py, '-c', 'import numpy; print(numpy.get_include())',
                          check : true).stdout().strip()
  subdir('jamscope')
endif

# The pytest suite against the built tree, and (tests/test_pip.py) against
# what `pip install .` installs into a fresh virtual environment.
if have_python and install_all
  have_pytest = run_command(py, '-c', 'import pytest, PIL, matplotlib',
                            check : false).returncode() == 0
  py_env = ['PYTHONPATH=' + meson.current_build_dir(),
            'JAMSCOPE_CLI=' + jamscope_exe.full_path(),
            'PYTHONDONTWRITEBYTECODE=1']
  if get_option('b_sanitize') != 'none'
    # Python itself is not instrumented: the sanitizers' runtimes go first,
    # and the interpreter's deliberate leaks at exit are not ours.
    runtimes = []
    foreach lib : ['asan', 'ubsan']
      if get_option('b_sanitize').contains(lib.substring(0, 1) == 'a' ? 'address' : 'undefined')
        runtimes += run_command(cc, '-print-file-name=lib' + lib + '.so',
                                check : true).stdout().strip()
      endif
    endforeach
    py_env += ['LD_PRELOAD=' + ' '.join(runtimes), 'ASAN_OPTIONS=detect_leaks=0']
  endif
  if have_pytest
    test('python', py, args : ['-m', 'pytest', '-q', '-p', 'no:cacheprovider',
                               meson.current_source_dir() / 'tests'],
         env : py_env, depends : jamscope_ext, suite : 'python', timeout : 600,
         # The GIL and Ctrl-C tests time a second thread: alone on the cores.
         is_parallel : false)
    test('python-docs', py, args : [files('../tests/test_python_docs.py'),
                                    meson.project_source_root(), python_tree],
         env : py_env, depends : jamscope_ext, suite : 'python', timeout : 300)
    if get_option('b_sanitize') == 'none'
      test('python-pip', py, args : [files('../tests/test_pip.py'), meson.project_source_root(),
                                     jamscope_exe.full_path()],
           suite : 'python', timeout : 900, is_parallel : false)
    endif
  else
    warning('pytest, PIL or matplotlib missing for ' + py.full_path() +
            ': the Python tests are not run (tools/bootstrap installs them)')
  endif
endif
