# libcore optim tests: DIRECT-L on the standard test functions, its capacity, inputs and memory.
optim_tests = executable('libcore_optim_tests',
  'test_direct_hull.cpp',
  'test_direct_l.cpp',
  dependencies: [libcore_dep, gtest_dep, allocation_counter_dep])
test('libcore_optim', optim_tests, protocol: 'gtest', timeout: 300)
