# amb-host, the onboard program. Commands of other areas arrive through host_app_sources/host_app_deps.
amb_host = executable('amb-host',
  'main.cpp',
  'can_command.cpp',
  'inherited_socket.cpp',
  'config_command.cpp',
  host_app_sources,
  openni2_enabled ? ['run_command.cpp', 'served_camera.cpp'] : [],
  cpp_args: ['-DAMB_HOST_VERSION="' + meson.project_version() + '"'],
  dependencies: [firmware_host_dep, host_chain_dep, host_app_deps],
  install: true)
