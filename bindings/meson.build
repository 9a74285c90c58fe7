# The Python module amb_core (pybind11): libcore for the harness, numpy in and out. Each module of
# libcore binds itself in its own file; module.cpp calls them.
py = import('python').find_installation(required: get_option('python'))
pybind11_dep = dependency('pybind11', required: get_option('python'))
if py.found() and pybind11_dep.found()
  # The OpenNI2 camera (amb_core.OpenNI2Camera) when firmware_host was built with it.
  openni2_bindings = openni2_enabled ? {'sources': ['openni2.cpp'], 'deps': [openni2_camera_dep,
    declare_dependency(compile_args: '-DAMB_BINDINGS_WITH_OPENNI2')]} : {'sources': [], 'deps': []}
  amb_core_module = py.extension_module('amb_core',
    'module.cpp',
    'errors.cpp',
    'cloud.cpp',
    'icp.cpp',
    'surfel.cpp',
    'registration.cpp',
    'hand_tracker.cpp',
    'kinematics.cpp',
    'identify_kinematics.cpp',
    'flow.cpp',
    'optim.cpp',
    'box.cpp',
    'box_exploration.cpp',
    'host.cpp',
    'python_devices.cpp',
    'chain.cpp',
    'epos.cpp',
    openni2_bindings['sources'],
    dependencies: [libcore_dep, host_chain_dep, pybind11_dep, py.dependency(), host_registration_dep] +
      host_box_bindings_deps + openni2_bindings['deps'],
    override_options: ['cpp_rtti=true'],
    install: true)
endif
