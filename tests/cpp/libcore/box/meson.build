# libcore box tests (Sec. 6.4): the model, the fitness, tracking and its initialisation over frames the
# tests draw themselves.
box_tests = executable('libcore_box_tests',
  'synthetic_box.cpp',
  'test_box_fitness.cpp',
  'test_box_model.cpp',
  'test_box_tracking.cpp',
  'test_image_pyramid.cpp',
  'test_se3.cpp',
  dependencies: [libcore_dep, gtest_dep, allocation_counter_dep])
test('libcore_box', box_tests, protocol: 'gtest', timeout: 600)
