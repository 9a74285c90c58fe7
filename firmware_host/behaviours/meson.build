# The exploratory behaviours over Robot and Camera (and the hand tracker). Each adds its sources here.
host_behaviours_lib = static_library('ambhost_behaviours',
  'identify_kinematics.cpp',
  'pose_average.cpp',
  dependencies: [host_models_dep])

host_behaviours_dep = declare_dependency(link_with: host_behaviours_lib,
  include_directories: include_directories('.'), dependencies: [host_models_dep])
