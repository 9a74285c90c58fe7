# libcore flow tests (Sec. 4.2.1-4.2.2): block matching kernels, wave detection, template tracking.
flow_tests = executable('libcore_flow_tests',
  'test_block_flow.cpp',
  'test_sad_kernels.cpp',
  'test_template_tracker.cpp',
  'test_wave_detector.cpp',
  dependencies: [libcore_dep, gtest_dep, allocation_counter_dep])
test('libcore_flow', flow_tests, protocol: 'gtest', timeout: 300)

# For `amb bench flow`: allocations of the block flow over the bench's own frames.
flow_allocations = executable('libcore_flow_allocations', 'flow_allocations.cpp',
  dependencies: [libcore_dep, allocation_counter_dep])
