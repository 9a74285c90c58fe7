# The models' files: the kinematic model (Sec. 4.2.4.3) as JSON, DH table and URDF, point clouds and the
# hand's surfel model (Sec. 4.2.3.2) as PLY.
nlohmann_json_dep = dependency('nlohmann_json')

host_models_lib = static_library('ambhost_models',
  'atomic_file.cpp',
  'dh_table.cpp',
  'kinematic_model.cpp',
  'model_json.cpp',
  'point_cloud_ply.cpp',
  'urdf.cpp',
  dependencies: [firmware_host_dep, nlohmann_json_dep])

host_models_dep = declare_dependency(link_with: host_models_lib,
  include_directories: include_directories('.'), dependencies: [firmware_host_dep])
