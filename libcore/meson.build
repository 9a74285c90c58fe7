# libcore: the fixed-memory algorithms. Each module adds its sources to libcore_sources.
libcore_inc = include_directories('include')

# Eigen checks at run time that no kernel allocates (tests switch allocation off around their loops).
libcore_args = ['-DEIGEN_RUNTIME_NO_MALLOC']

libcore_sources = files(
  'src/core/error_text.cpp',
  'src/core/status.cpp',
  'src/core/version.cpp',
  'src/cloud/c_api.cpp',
  'src/cloud/depth_cloud.cpp',
)

# C++ users (firmware_host, bindings, tests) link the static archive and use the C++ headers.
libcore_static = static_library('ambcore', libcore_sources,
  include_directories: libcore_inc,
  cpp_args: libcore_args,
  dependencies: [eigen_dep],
  pic: true,
  override_options: ['cpp_eh=none', 'cpp_rtti=false'])

libcore_dep = declare_dependency(link_with: libcore_static, include_directories: libcore_inc,
  compile_args: libcore_args, dependencies: [eigen_dep])

# C users (firmware consumers, the cffi check) load the shared library, which exports amb_* only.
libcore_shared = shared_library('ambcore', link_whole: libcore_static,
  link_args: ['-Wl,--version-script=' + meson.current_source_dir() / 'amb.map'],
  link_depends: 'amb.map',
  version: meson.project_version(),
  install: true)
install_subdir('include/amb', install_dir: get_option('includedir'))
