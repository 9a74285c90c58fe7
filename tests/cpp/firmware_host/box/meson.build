# firmware_host box tests (Sec. 6.4.4): outlines and proposals from drawn top-down images, the haptic test,
# placement, frame preparation, and hinge tests over the libcore box tests' drawn frames.
if host_box_bindings_deps.length() > 0
  box_host_tests = executable('firmware_host_box_tests',
    'test_box_outline.cpp',
    'test_hinge_exploration.cpp',
    'test_hinge_proposals.cpp',
    'test_hinge_tests.cpp',
    '../../libcore/box/synthetic_box.cpp',
    include_directories: include_directories('../../libcore/box'),
    dependencies: [host_box_dep, gtest_dep])
  test('firmware_host_box', box_host_tests, protocol: 'gtest', timeout: 600)
endif

# amb bench box runs this (it links the allocation counter, so it lives with the tests).
if host_box_bindings_deps.length() > 0
  box_frame_allocations = executable('box_frame_allocations', 'box_frame_allocations.cpp',
    include_directories: include_directories('../../../../firmware_host/behaviours'),
    dependencies: [host_box_dep, allocation_counter_dep])
endif
