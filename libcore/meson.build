# libcore: the fixed-memory algorithms. Each module adds its sources to libcore_sources.
libcore_inc = include_directories('include')

# Eigen checks at run time that no kernel allocates (tests switch allocation off around their loops).
libcore_args = ['-DEIGEN_RUNTIME_NO_MALLOC']

libcore_sources = files(
  'src/core/error_text.cpp',
  'src/core/image_checks.cpp',
  'src/core/status.cpp',
  'src/core/version.cpp',
  'src/cloud/c_api.cpp',
  'src/cloud/depth_cloud.cpp',
  'src/cloud/depth_smoothing.cpp',
  'src/cloud/cloud_box.cpp',
  'src/cloud/cloud_selection.cpp',
  'src/cloud/erosion.cpp',
  'src/cloud/normals.cpp',
  'src/cloud/rigid_transform.cpp',
  'src/icp/c_api.cpp',
  'src/icp/point_to_plane.cpp',
  'src/icp/point_to_point.cpp',
  'src/icp/projective_association.cpp',
  'src/icp/projective_icp.cpp',
  'src/surfel/c_api.cpp',
  'src/surfel/surfel_merge.cpp',
  'src/surfel/surfel_model.cpp',
  'src/surfel/surfel_removal.cpp',
  'src/kinematics/axis_fit.cpp',
  'src/kinematics/c_api.cpp',
  'src/kinematics/chain.cpp',
  'src/kinematics/denavit_hartenberg.cpp',
  'src/kinematics/inverse_kinematics.cpp',
  'src/kinematics/rigid.cpp',
  'src/kinematics/screw.cpp',
  'src/flow/block_flow.cpp',
  'src/flow/c_api.cpp',
  'src/flow/connected_blocks.cpp',
  'src/flow/grey.cpp',
  'src/flow/sad_kernel_dispatch.cpp',
  'src/flow/sad_search_avx2.cpp',
  'src/flow/sad_search_neon.cpp',
  'src/flow/sad_search_scalar.cpp',
  'src/flow/sad_search_sse2.cpp',
  'src/flow/subpixel.cpp',
  'src/flow/template_tracker.cpp',
  'src/flow/wave_detector.cpp',
  'src/optim/c_api.cpp',
  'src/optim/direct_hull.cpp',
  'src/optim/direct_l.cpp',
  'src/box/box_fit.cpp',
  'src/box/box_hinges.cpp',
  'src/box/box_model.cpp',
  'src/box/box_tracker.cpp',
  'src/box/c_api.cpp',
  'src/box/colour_fit.cpp',
  'src/box/colour_histogram.cpp',
  'src/box/edge_fit.cpp',
  'src/box/image_pyramid.cpp',
  'src/box/initial_search.cpp',
  'src/box/polygon.cpp',
  'src/box/se3.cpp',
)

# C++ users (firmware_host, bindings, tests) link the static archive and use the C++ headers.
libcore_static = static_library('ambcore', libcore_sources,
  include_directories: libcore_inc,
  cpp_args: libcore_args,
  dependencies: [eigen_dep],
  pic: true,
  override_options: ['cpp_eh=none', 'cpp_rtti=false'])

libcore_dep = declare_dependency(link_with: libcore_static, include_directories: libcore_inc,
  compile_args: libcore_args, dependencies: [eigen_dep])

# C users (firmware consumers, the cffi check) load the shared library, which exports amb_* only.
libcore_shared = shared_library('ambcore', link_whole: libcore_static,
  link_args: ['-Wl,--version-script=' + meson.current_source_dir() / 'amb.map'],
  link_depends: 'amb.map',
  version: meson.project_version(),
  install: true)
install_subdir('include/amb', install_dir: get_option('includedir'))
