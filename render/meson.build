# The sinks.  Each depends on the core's public header and on one outside
# library; only the CLI links them.
png_dep = dependency('libpng', version : '>=1.6', required : get_option('png'))

cairo_dep = dependency('cairo', version : '>=1.16', required : get_option('cairo'))

render_sources = files('anim_writer.c', 'density_sink.c', 'error.c', 'figure_csv.c', 'figure_data.c', 'figure_open.c', 'figure_size.c',
                       'format.c', 'frame_moves.c', 'gallery_page.c', 'html_buf.c', 'frame_queue.c', 'geometry.c', 'output.c',
                       'palette.c', 'pattern_file.c', 'raster.c', 'report_content.c', 'run.c',
                       'run_split.c', 'sink.c', 'stats_open.c', 'stats_road.c', 'stats_table.c',
                       'sweep_identity.c', 'sweep_rows.c',
                       'sweep_shards.c', 'sweep_table.c', 'writer.c')
render_deps = []
if png_dep.found()
  render_sources += files('png_frame.c', 'png_sink.c')
  render_deps += [png_dep, dependency('zlib')]
endif
if cairo_dep.found()
  render_sources += files('figure_sink.c', 'figure_surface.c', 'fonts.c', 'plot.c', 'plot_map.c',
                       'report.c', 'report_html.c')
  render_deps += [cairo_dep, m_dep]
  if png_dep.found()
    render_sources += files('figure_png.c')
  endif
endif

osmesa_dep = dependency('osmesa', required : get_option('osmesa'))
gl_linked = get_option('b_sanitize') != 'none'
egl_dep = dependency('egl', required : get_option('egl'))
gif_dep = cc.find_library('gif', has_headers : ['gif_lib.h'], required : get_option('gif'))
video_deps = []
foreach lib : ['libavcodec', 'libavformat', 'libavutil', 'libswscale']
  video_deps += dependency(lib, required : get_option('video'))
endforeach
video_found = true
foreach d : video_deps
  video_found = video_found and d.found()
endforeach
if video_found
  # Headers only, opened on first use (video_loader.h says why); sanitizer
  # builds link them.
  render_sources += files('video_loader.c', 'video_writer.c')
  foreach d : video_deps
    render_deps += get_option('b_sanitize') != 'none' ? d : d.partial_dependency(compile_args : true, includes : true)
  endforeach
  render_deps += dependency('dl')
endif
if gif_dep.found()
  render_sources += files('gif_writer.c')
  render_deps += gif_dep
endif
if osmesa_dep.found() and cairo_dep.found()
  shader_files = files('../shaders/car.vert', '../shaders/car.frag', '../shaders/road.vert',
                       '../shaders/road.frag', '../shaders/caption.vert',
                       '../shaders/caption.frag')
  shaders_c = custom_target('shaders',
    input : shader_files,
    output : ['shaders.c', 'shaders.h'],
    command : [find_program('python3'), files('../shaders/embed.py'), '@OUTPUT0@',
               '@OUTPUT1@', '@INPUT@'])
  # Headers only: gl_loader.c opens the libraries when an animation asks;
  # sanitizer builds link them (gl_loader.c says why).
  render_sources += [files('gl_api.c', 'gl_loader.c', 'gl_sink.c'), shaders_c]
  gl_deps = [osmesa_dep] + (egl_dep.found() ? [egl_dep] : [])
  foreach d : gl_deps
    render_deps += gl_linked ? d : d.partial_dependency(compile_args : true, includes : true)
  endforeach
  render_deps += dependency('dl')
endif

# Every public function exists in every build: the absent backends' say
# JAM_ENOTSUP.
gl_built = osmesa_dep.found() and cairo_dep.found()
render_sources += files('absent.c')
render_c_args = [
  '-DJAM_RENDER_PNG=' + (png_dep.found() ? '1' : '0'),
  '-DJAM_RENDER_CAIRO=' + (cairo_dep.found() ? '1' : '0'),
  '-DJAM_RENDER_GL=' + (gl_built ? '1' : '0'),
  '-DJAM_RENDER_GIF=' + (gif_dep.found() ? '1' : '0'),
  '-DJAM_RENDER_VIDEO=' + (video_found ? '1' : '0'),
  '-DJAM_VIDEO_LINKED=' + (video_found and get_option('b_sanitize') != 'none' ? '1' : '0'),
  '-DJAM_GL_LINKED=' + (gl_built and gl_linked ? '1' : '0'),
]

# libjamscope-render, shared (against the shared core) and static; the
# shared one exports what jamscope_render.h declares.
render_map = custom_target('libjamscope-render.map', output : 'libjamscope-render.map',
  input : files('../include/jamscope/jamscope_render.h'),
  command : [find_program('python3'), export_map, '@OUTPUT@', '@INPUT@'])
# Two targets, not both_libraries: the static one must not carry the
# shared core along, or a program linking both static libraries takes
# what only the renderers call from libjamscope.so.
render_args = { 'include_directories' : [include_directories('.'), core_inc],
  'dependencies' : render_deps + [m_dep, core_threads],
  'c_args' : render_c_args }
jam_render_shared = shared_library('jamscope-render', render_sources, version_h,
  kwargs : render_args,
  link_with : jam_core_both.get_shared_lib(),
  version : meson.project_version(), soversion : lib_soversion,
  link_args : version_script ? ['-Wl,--version-script=' + render_map.full_path()] : [],
  link_depends : render_map,
  install : install_all)
jam_render = static_library('jamscope-render',
  objects : jam_render_shared.extract_all_objects(recursive : false),
  install : install_all)

render_dep = declare_dependency(
  link_with : jam_render,
  include_directories : include_directories('.'),
  dependencies : [core_dep] + render_deps)
