# The chain (chain.hpp): the behaviours run as layers, each fed by the ones before it, into one models
# folder; the layers' parameters from the robot description's [behaviours] tables.
host_chain_lib = static_library('ambhost_chain',
  'behaviour_settings.cpp',
  'layer_configs.cpp',
  'models_folder.cpp',
  'hand_location_file.cpp',
  'find_hand_layer.cpp',
  'centre_layer.cpp',
  'hand_model_layer.cpp',
  'kinematics_layer.cpp',
  'chain.cpp',
  dependencies: [host_behaviours_dep, tomlplusplus_dep, nlohmann_json_dep])

host_chain_dep = declare_dependency(link_with: host_chain_lib,
  include_directories: include_directories('.'), dependencies: [host_behaviours_dep, nlohmann_json_dep])
