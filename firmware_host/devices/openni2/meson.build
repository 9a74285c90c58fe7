# The Kinect through OpenNI2 (see README.md): OpenNI2Camera, the project's OpenNI2 driver that serves
# fixture folders (libamb_fixture.so).
openni2_dep = dependency('libopenni2', required: get_option('openni2'))
png_dep = dependency('libpng', required: get_option('openni2'))
json_dep = dependency('nlohmann_json', required: get_option('openni2'))
openni2_enabled = openni2_dep.found() and png_dep.found() and json_dep.found()

if openni2_enabled
  openni2_camera_lib = static_library('amb_openni2', 'openni2_camera.cpp',
    dependencies: [firmware_host_dep, openni2_dep])
  openni2_camera_dep = declare_dependency(link_with: openni2_camera_lib,
    include_directories: include_directories('.'), dependencies: [firmware_host_dep, openni2_dep])

  # Reading fixture folders and their PNGs (also unit-tested on its own).
  fixture_files_lib = static_library('amb_fixture_files',
    'fixture_driver/fixture_folder.cpp',
    'fixture_driver/png_decoder.cpp',
    dependencies: [png_dep, json_dep],
    pic: true)
  fixture_files_dep = declare_dependency(link_with: fixture_files_lib,
    include_directories: include_directories('fixture_driver'), dependencies: [png_dep])

  # OpenNI2 loads the driver itself, so it needs OpenNI2's headers only; it exports the driver ABI alone.
  fixture_driver = shared_library('amb_fixture',
    'fixture_driver/fixture_driver.cpp',
    'fixture_driver/fixture_device.cpp',
    'fixture_driver/fixture_stream.cpp',
    'fixture_driver/kinect_device.cpp',
    'fixture_driver/live_device.cpp',
    dependencies: [openni2_dep.partial_dependency(compile_args: true, includes: true), fixture_files_dep,
                   json_dep, dependency('threads')],
    gnu_symbol_visibility: 'hidden',
    soversion: '0',  # Debian's OpenNI2 loads lib*.so.0 from its repository, upstream's lib*.so
    install: true,
    install_dir: get_option('libdir') / 'OpenNI2' / 'Drivers')

  # Runs a command with OpenNI2 seeing this driver and OpenNI2's file driver, the system left unchanged.
  with_fixture_driver = find_program('with_fixture_driver.sh')
endif
