# The exploratory behaviours over Robot and Camera (and the hand tracker). Each adds its sources here.
host_behaviours_lib = static_library('ambhost_behaviours',
  'identify_kinematics.cpp',
  'pose_average.cpp',
  # Sec. 4.2.1-4.2.2: finding the hand by its wave, centring it (Algorithm 1)
  'centre_hand.cpp',
  'centring_step.cpp',
  'image_jacobian.cpp',
  'locate_hand_with_wave.cpp',
  'unidirectional_move.cpp',
  'wave_episode.cpp',
  # Sec. 4.2.3: building the hand's model while the wrist turns, tracking it
  'build_hand_model.cpp',
  'hand_tracker.cpp',
  dependencies: [host_models_dep])

host_behaviours_dep = declare_dependency(link_with: host_behaviours_lib,
  include_directories: include_directories('.'), dependencies: [host_models_dep])
