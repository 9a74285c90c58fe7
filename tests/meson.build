# C++ unit tests (GoogleTest), run by `meson test`. Each area adds its sources to its own list.
gtest_dep = dependency('gtest', main: true, required: get_option('tests'))
if gtest_dep.found() and meson.is_cross_build()
  # A cross build compiles GoogleTest from the build machine's sources (cross/*.ini): once, into an archive,
  # not into every test program, and so that, as with the system's libgtest_main.a, a program with a main()
  # of its own does not get gtest's.
  gtest_from_source = static_library('gtest_from_source', dependencies: gtest_dep)
  gtest_dep = declare_dependency(link_with: gtest_from_source,
    dependencies: gtest_dep.partial_dependency(compile_args: true, includes: true, link_args: true))
endif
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

  # Sec. 4.2.3: depth clouds, projective ICP and surfel fusion, against synthetic scenes.
  hand_model_tests = executable('libcore_hand_model_tests',
    'cpp/libcore/cloud/synthetic_depth.cpp',
    'cpp/libcore/cloud/test_cloud_filtering.cpp',
    'cpp/libcore/cloud/test_cloud_normals.cpp',
    'cpp/libcore/cloud/test_cloud_selection.cpp',
    'cpp/libcore/cloud/test_depth_smoothing.cpp',
    'cpp/libcore/icp/test_icp_steps.cpp',
    'cpp/libcore/icp/test_projective_icp.cpp',
    'cpp/libcore/surfel/test_hand_model_pipeline.cpp',
    'cpp/libcore/surfel/test_surfel_model.cpp',
    include_directories: include_directories('cpp/libcore/cloud'),
    dependencies: [libcore_dep, gtest_dep, allocation_counter_dep])
  test('libcore_hand_model', hand_model_tests, protocol: 'gtest', timeout: 300)
  # firmware_host/registration: kd-tree ICP and PLY files.
  registration_tests = executable('registration_tests',
    'cpp/libcore/cloud/synthetic_depth.cpp',
    'cpp/registration/test_registration.cpp',
    include_directories: include_directories('cpp/libcore/cloud'),
    dependencies: [host_registration_dep, libcore_dep, gtest_dep])
  test('registration', registration_tests, protocol: 'gtest', timeout: 300)

  # firmware_host/behaviours: BuildHandModel and TrackHand over a fake robot and camera. Not in a cross
  # build: under qemu-user it runs for more than half an hour (about 70 s natively); libcore_hand_model
  # runs the ICP and surfel steps beneath it there.
  if not meson.is_cross_build()
    hand_behaviour_tests = executable('hand_model_behaviour_tests',
      'cpp/libcore/cloud/synthetic_depth.cpp',
      'cpp/behaviours/test_build_hand_model.cpp',
      include_directories: include_directories('cpp/libcore/cloud'),
      dependencies: [host_behaviours_dep, libcore_dep, gtest_dep])
    test('hand_model_behaviours', hand_behaviour_tests, protocol: 'gtest', timeout: 300)
  endif

  # Run by amb bench icp: counts the allocations of HandTracker's tracking and merging on the bench's frames.
  executable('hand_tracker_allocations',
    'cpp/behaviours/hand_tracker_allocations.cpp',
    dependencies: [host_chain_dep, host_behaviours_dep, host_models_dep, libcore_dep, allocation_counter_dep])

  # Sec. 4.2.4: screws, joint axes from sweeps, the zero-reference chain, DH and inverse kinematics.
  kinematics_tests = executable('libcore_kinematics_tests',
    'cpp/libcore/kinematics/test_axis_fit.cpp',
    'cpp/libcore/kinematics/test_chain.cpp',
    'cpp/libcore/kinematics/test_denavit_hartenberg.cpp',
    'cpp/libcore/kinematics/test_inverse_kinematics.cpp',
    'cpp/libcore/kinematics/test_screw.cpp',
    include_directories: include_directories('cpp/libcore/kinematics'),
    dependencies: [libcore_dep, gtest_dep, allocation_counter_dep])
  test('libcore_kinematics', kinematics_tests, protocol: 'gtest', timeout: 300)

  # Sec. 4.2.4.3: the kinematic model's files (firmware_host/models).
  model_file_tests = executable('model_file_tests', 'cpp/models/test_model_files.cpp',
    dependencies: [host_models_dep, gtest_dep])
  test('model_files', model_file_tests, protocol: 'gtest', timeout: 120)

  # Sec. 4.2.4: the IdentifyKinematics behaviour on a robot with known kinematics.
  behaviour_tests = executable('identify_kinematics_tests', 'cpp/behaviours/test_identify_kinematics.cpp',
    dependencies: [host_behaviours_dep, gtest_dep])
  test('identify_kinematics', behaviour_tests, protocol: 'gtest', timeout: 300)

  # The hand tracker's motion prediction.
  constant_velocity_tests = executable('constant_velocity_tests', 'cpp/behaviours/test_constant_velocity.cpp',
    dependencies: [host_behaviours_dep, gtest_dep])
  test('constant_velocity', constant_velocity_tests, protocol: 'gtest', timeout: 60)

  subdir('cpp/firmware_host')
  subdir('cpp/firmware_host/openni2')
  subdir('cpp/libcore/flow')
  subdir('cpp/libcore/optim')
  subdir('cpp/libcore/box')
  subdir('cpp/firmware_host/box')
  subdir('cpp/behaviours/hand_finding')
  subdir('cpp/chain')
endif
