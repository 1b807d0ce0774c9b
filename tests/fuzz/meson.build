# Fuzz targets, one per parser.  Without -Dfuzz=enabled each is linked with
# a plain main (replay.c) and `meson test` replays its corpus (seeds and
# every crash found, corpus/NAME/) under the build's sanitizers; with it
# (clang), each is a libFuzzer binary:
#   CC=clang meson setup build-fuzz -Dfuzz=enabled -Db_sanitize=address,undefined
#   build-fuzz/tests/fuzz/fuzz_init_spec tests/fuzz/corpus/init_spec
fuzz_inc = include_directories('.', '../../src/cli')
fuzz_targets = {
  'init_spec' : [files('fuzz_init_spec.c'), [core_dep]],
  'numbers' : [files('fuzz_numbers.c'), [core_dep]],
  'patterns' : [files('fuzz_patterns.c'), [core_dep]],
  'gallery_spec' : [files('fuzz_gallery_spec.c', '../../src/cli/gallery_spec.c'), []],
  'sweep_files' : [files('fuzz_sweep_files.c'), [cli_dep]],
}
libfuzzer = get_option('fuzz').enabled()
if libfuzzer and meson.get_compiler('c').get_id() != 'clang'
  error('-Dfuzz=enabled needs clang (CC=clang meson setup ...)')
endif
foreach name, t : fuzz_targets
  corpus = meson.current_source_dir() / 'corpus' / name
  if libfuzzer
    exe = executable('fuzz_' + name, t[0], dependencies : t[1], include_directories : fuzz_inc,
                     c_args : ['-fsanitize=fuzzer'], link_args : ['-fsanitize=fuzzer'])
    test('fuzz-' + name, exe, args : ['-runs=0', corpus], suite : 'fuzz')
  else
    exe = executable('fuzz_' + name + '_replay', t[0], files('replay.c'), dependencies : t[1],
                     include_directories : fuzz_inc)
    test('fuzz-' + name, exe, args : [corpus], suite : 'fuzz')
    test('fuzz-' + name + '-mutate', exe, args : ['--mutate', '60', '--seed', '1', corpus],
         suite : 'long', timeout : 300)
    if name == 'sweep_files'
      # Files from other machines: mutated for a bounded time in every run
      # (CI's too), not only in the long suite.
      test('fuzz-' + name + '-mutate-short', exe,
           args : ['--mutate', '20', '--seed', '7', corpus], suite : 'fuzz', timeout : 120)
    endif
  endif
endforeach

# The whole command line (fuzz_cli.c): every command through cli_main, each
# input in a child process.  The default suite replays the corpus; the long
# suite mutates it for four minutes under the build's sanitizers.
cli_corpus = meson.current_source_dir() / 'corpus' / 'cli'
if libfuzzer
  fuzz_cli = executable('fuzz_cli', files('fuzz_cli.c'), dependencies : cli_dep,
                        include_directories : fuzz_inc,
                        c_args : ['-fsanitize=fuzzer'], link_args : ['-fsanitize=fuzzer'])
  test('fuzz-cli', fuzz_cli, args : ['-runs=0', cli_corpus], suite : 'fuzz', timeout : 600)
else
  fuzz_cli = executable('fuzz_cli_replay', files('fuzz_cli.c', 'replay.c'),
                        dependencies : cli_dep, include_directories : fuzz_inc)
  test('fuzz-cli', fuzz_cli, args : [cli_corpus], suite : 'fuzz', timeout : 600)
  test('fuzz-cli-mutate', fuzz_cli, args : ['--mutate', '240', '--seed', '1', cli_corpus],
       suite : 'long', timeout : 900)
endif
