# OpenNI2 camera, fixture driver and .oni record/replay. The end-to-end tests are in tests/python/openni2
# (they make fixtures with Pillow and read them back through OpenNI2 with openni2_probe); the unit tests
# of the driver's fixture reading and PNG decoding are here.
if openni2_enabled
  openni2_probe = executable('openni2_probe', 'openni2_probe.cpp',
    dependencies: [openni2_camera_dep, allocation_counter_dep, dependency('zlib')])

  openni2_tests = executable('openni2_tests',
    'test_fixture_folder.cpp',
    'test_png_decoder.cpp',
    dependencies: [fixture_files_dep, gtest_dep, allocation_counter_dep])
  test('openni2', openni2_tests, protocol: 'gtest', timeout: 120)
endif
