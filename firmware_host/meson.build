# firmware_host: the onboard side (drivers, behaviours, the amb-host program) over libcore.
#
# The core library ambhost (robot description, CANopen, EPOS) is built here; folders of other areas
# (behaviours, camera drivers, ...) come after it with their own subdir() lines below and may add to
# host_app_sources / host_app_deps so that amb-host links what their commands need. app/ comes last.
# Public headers in include/amb/host; the drivers' headers sit beside their sources, in folders named
# after what they implement (can/, canopen/301 and canopen/402 for the CiA specifications, epos/).
host_inc = include_directories('include', '.')
tomlplusplus_dep = dependency('tomlplusplus')

host_sources = files(
  'src/config/joint_units.cpp',
  'src/config/robot_config.cpp',
  'can/bus_clock.cpp',
  'can/bus_load.cpp',
  'can/can_bus.cpp',
  'can/candump_log.cpp',
  'can/error_frame.cpp',
  'can/lockstep_clock.cpp',
  'can/pcapng_reader.cpp',
  'canopen/301/emcy.cpp',
  'canopen/301/frame_decoder.cpp',
  'canopen/301/heartbeat_consumer.cpp',
  'canopen/301/nmt.cpp',
  'canopen/301/object_dictionary.cpp',
  'canopen/301/pdo_mapping.cpp',
  'canopen/301/sdo_abort.cpp',
  'canopen/301/sdo_client.cpp',
  'canopen/301/sdo_server.cpp',
  'canopen/301/sync_producer.cpp',
  'canopen/402/drive_state.cpp',
  'canopen/402/profile_motion.cpp',
  'epos/epos_robot.cpp',
  'epos/frame_outbox.cpp',
  'epos/joint_model_motors.cpp',
  'epos/profile_motor.cpp',
  'epos/safety_layer.cpp',
  'epos/simulated_epos.cpp',
  'epos/simulated_drives.cpp',
  'epos/simulated_epos_robot.cpp',
  'epos/simulated_network.cpp',
)

host_lib = static_library('ambhost', host_sources,
  include_directories: host_inc,
  dependencies: [libcore_dep, tomlplusplus_dep])

firmware_host_dep = declare_dependency(link_with: host_lib, include_directories: host_inc,
  dependencies: [libcore_dep])

# amb-host's subcommands: each area adds the files of its own commands (and what they link).
host_app_sources = []
host_app_deps = []

# ---- folders of other areas (keep this line and add yours below it) ----
subdir('openni2')
subdir('models')
subdir('registration')
subdir('behaviours')
subdir('chain')
subdir('box')

subdir('app')
