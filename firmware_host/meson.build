# firmware_host: the onboard side (devices, behaviours, models, the amb-host program) over libcore;
# firmware_host/README.md names every folder's job.
#
# The core library ambhost is built here: the robot description (config/) and the EPOS drives over CAN and
# CANopen (devices/can, devices/canopen/301 and /402 for the CiA specifications, devices/epos). The other
# folders follow with their own subdir(), each one library over the ones before it, and app/ (amb-host) last.
# Headers sit beside their sources; include/amb/host holds the interfaces every folder shares (Robot,
# Camera, Status, LibcoreComponent). config/ and devices/ are included by their path from here
# ("devices/can/can_bus.hpp"), the other folders' headers by name.
host_inc = include_directories('include', '.')
tomlplusplus_dep = dependency('tomlplusplus')

host_sources = files(
  'config/joint_units.cpp',
  'config/robot_config.cpp',
  'devices/can/bus_clock.cpp',
  'devices/can/bus_load.cpp',
  'devices/can/can_bus.cpp',
  'devices/can/candump_log.cpp',
  'devices/can/error_frame.cpp',
  'devices/can/lockstep_clock.cpp',
  'devices/can/pcapng_reader.cpp',
  'devices/canopen/301/emcy.cpp',
  'devices/canopen/301/frame_decoder.cpp',
  'devices/canopen/301/heartbeat_consumer.cpp',
  'devices/canopen/301/nmt.cpp',
  'devices/canopen/301/object_dictionary.cpp',
  'devices/canopen/301/pdo_mapping.cpp',
  'devices/canopen/301/sdo_abort.cpp',
  'devices/canopen/301/sdo_client.cpp',
  'devices/canopen/301/sdo_server.cpp',
  'devices/canopen/301/sync_producer.cpp',
  'devices/canopen/402/drive_state.cpp',
  'devices/canopen/402/profile_motion.cpp',
  'devices/epos/epos_robot.cpp',
  'devices/epos/frame_outbox.cpp',
  'devices/epos/joint_model_motors.cpp',
  'devices/epos/profile_motor.cpp',
  'devices/epos/safety_layer.cpp',
  'devices/epos/simulated_epos.cpp',
  'devices/epos/simulated_drives.cpp',
  'devices/epos/simulated_epos_robot.cpp',
  'devices/epos/simulated_network.cpp',
)

host_lib = static_library('ambhost', host_sources,
  include_directories: host_inc,
  dependencies: [libcore_dep, tomlplusplus_dep])

firmware_host_dep = declare_dependency(link_with: host_lib, include_directories: host_inc,
  dependencies: [libcore_dep])

subdir('devices/openni2')
subdir('models')
subdir('registration')
subdir('behaviours')
subdir('chain')
subdir('box')

subdir('app')
