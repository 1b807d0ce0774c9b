# The command-line front end; the executable itself is declared at the top
# so that it lands in the build folder's root (build/jamscope).
cli_sources = files(
  'args.c',
  'cmd_animate.c',
  'check.c',
  'commands.c',
  'cmd_check.c',
  'cmd_diagram.c',
  'cmd_gallery.c',
  'cmd_plot.c',
  'cmd_print.c',
  'cmd_stats.c',
  'cmd_sweep.c',
  'gallery_spec.c',
  'format.c',
  'output.c',
  'queue.c',
  'sim.c',
  'stream.c',
  'sweep_mpi.c',
  'sweep_parts.c',
  'sweep_run.c',
)
