project('amb', 'cpp', 'c',
  version: '0.1.0',
  license: 'BSD-3-Clause',
  meson_version: '>= 1.3.0',
  default_options: ['cpp_std=c++17', 'c_std=c11', 'warning_level=3', 'buildtype=release',
                    'b_ndebug=false'])

eigen_dep = dependency('eigen3', version: '>= 3.4')

subdir('libcore')
subdir('firmware_host')
subdir('bindings')
subdir('tests')
