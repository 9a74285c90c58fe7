# Sec. 6.4.4: building box models with OpenCV (outline, edges per frame) and the hinge tests, over libcore's
# box tracker. Needs OpenCV (core and imgproc); without it nothing here is built.
opencv_dep = dependency('opencv4', required: get_option('opencv'))
host_box_bindings_deps = []
if opencv_dep.found()
  # core and imgproc only: linking every OpenCV module would slow every link that uses this.
  opencv_imgproc_dep = declare_dependency(
    dependencies: opencv_dep.partial_dependency(compile_args: true, includes: true),
    link_args: ['-lopencv_imgproc', '-lopencv_core'])
  host_box_lib = static_library('ambhost_box',
    'box_outline.cpp',
    'frame_preparation.cpp',
    'haptic_test.cpp',
    'hinge_exploration.cpp',
    'hinge_placement.cpp',
    'hinge_proposals.cpp',
    'hinge_refinement.cpp',
    'recorded_frames.cpp',
    dependencies: [firmware_host_dep, opencv_imgproc_dep])
  host_box_dep = declare_dependency(link_with: host_box_lib, include_directories: include_directories('.'),
    dependencies: [firmware_host_dep, opencv_imgproc_dep], compile_args: '-DAMB_HOST_WITH_BOX')
  host_box_bindings_deps = [host_box_dep]
endif
