# firmware_host unit tests (GoogleTest). AMB_SOURCE_ROOT lets tests read the robot descriptions in robots/.
firmware_host_tests = executable('firmware_host_tests',
  'test_robot_config.cpp',
  'test_joint_units.cpp',
  'test_can_bus.cpp',
  'test_can_inputs.cpp',
  'test_cia402.cpp',
  'test_epos_capture.cpp',
  'test_epos_robot.cpp',
  'test_joint_model_motors.cpp',
  'test_sdo.cpp',
  'test_bus_load.cpp',
  cpp_args: ['-DAMB_SOURCE_ROOT="' + meson.project_source_root() + '"'],
  dependencies: [firmware_host_dep, gtest_dep, allocation_counter_dep])
test('firmware_host', firmware_host_tests, protocol: 'gtest', timeout: 300)

# amb bench canopen runs this (it links the allocation counter, so it lives with the tests).
bench_canopen_cycle = executable('bench_canopen_cycle', 'bench_canopen_cycle.cpp',
  cpp_args: ['-DAMB_SOURCE_ROOT="' + meson.project_source_root() + '"'],
  dependencies: [firmware_host_dep, gtest_dep, allocation_counter_dep])

# amb eval canopen and its tests run this: a session's every frame as a candump log.
canopen_session_log = executable('canopen_session_log', 'canopen_session_log.cpp',
  cpp_args: ['-DAMB_SOURCE_ROOT="' + meson.project_source_root() + '"'],
  dependencies: [firmware_host_dep, gtest_dep])
