# The installed version header, from the project's version.
parts = meson.project_version().split('.')
public_version_h = configure_file(input : 'jamscope_version.h.in',
  output : 'jamscope_version.h',
  configuration : { 'MAJOR' : parts[0], 'MINOR' : parts[1], 'PATCH' : parts[2],
                    'VERSION' : meson.project_version() })
