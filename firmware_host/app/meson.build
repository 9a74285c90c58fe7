# amb-host, the onboard program: one file per command (main.cpp dispatches), over the libraries of the
# other folders.
amb_host = executable('amb-host',
  'main.cpp',
  'can_command.cpp',
  'config_command.cpp',
  'inherited_socket.cpp',
  'model_command.cpp',
  openni2_enabled ? ['record_command.cpp', 'run_command.cpp', 'served_camera.cpp'] : [],
  cpp_args: ['-DAMB_HOST_VERSION="' + meson.project_version() + '"'] +
            (openni2_enabled ? ['-DAMB_HOST_WITH_OPENNI2'] : []),
  dependencies: [firmware_host_dep, host_chain_dep, host_models_dep] + (openni2_enabled ? [openni2_camera_dep] : []),
  install: true)
