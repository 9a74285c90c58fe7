# C++ unit tests (GoogleTest), run by `meson test`. Each area adds its sources to its own list.
gtest_dep = dependency('gtest', main: true, required: get_option('tests'))
if gtest_dep.found()
  allocation_counter = static_library('allocation_counter', 'support/allocation_counter.cpp',
    dependencies: [eigen_dep])
  allocation_counter_dep = declare_dependency(link_whole: allocation_counter,
    include_directories: include_directories('support'))

  libcore_tests = executable('libcore_tests',
    'cpp/test_allocation_counter.cpp',
    'cpp/libcore/test_component.cpp',
    'cpp/libcore/test_depth_cloud.cpp',
    dependencies: [libcore_dep, gtest_dep, allocation_counter_dep])
  test('libcore', libcore_tests, protocol: 'gtest', timeout: 300)
endif
