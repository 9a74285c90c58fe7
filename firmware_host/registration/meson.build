# Registration of unorganised clouds (Sec. 5.1.5): kd-tree ICP with FLANN over libcore's step solvers (the
# clouds' PLY files are read by models/point_cloud_ply.hpp).
flann_dep = dependency('flann', required: get_option('flann'))
if flann_dep.found()
  host_registration_lib = static_library('ambhost_registration',
    'kdtree_icp.cpp',
    dependencies: [host_models_dep, flann_dep])
  host_registration_dep = declare_dependency(link_with: host_registration_lib,
    include_directories: include_directories('.'), dependencies: [host_models_dep, flann_dep])
else
  host_registration_dep = disabler()
endif
