project('amb', 'cpp', 'c',
  version: '0.1.0',
  license: 'BSD-3-Clause',
  meson_version: '>= 1.3.0',
  default_options: ['cpp_std=c++17', 'c_std=c11', 'warning_level=3', 'buildtype=release',
                    'b_ndebug=false'])

eigen_dep = dependency('eigen3', version: '>= 3.4')

# The fuzz build (fuzz/meson.build) instruments everything for libFuzzer's coverage feedback.
fuzzing = get_option('fuzz').enabled()
if fuzzing
  if meson.get_compiler('cpp').get_id() != 'clang'
    error('-Dfuzz=enabled needs clang (CC=clang CXX=clang++)')
  endif
  add_project_arguments('-fsanitize=fuzzer-no-link', language: ['c', 'cpp'])
endif

subdir('libcore')
subdir('firmware_host')
subdir('bindings')
subdir('tests')
subdir('fuzz')
