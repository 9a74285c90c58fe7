# fuzz/: one libFuzzer target for every parser of outside input (each file says what it feeds and which
# properties it checks). With -Dfuzz=enabled (clang; `./amb fuzz` configures build-fuzz/ so) each target is
# a fuzzer linked with libFuzzer. Otherwise, where the unit tests are built, each is a replay program
# (replay_main.cpp) and meson test feeds it the committed inputs in regressions/TARGET/: the inputs that
# once crashed or broke a property, and a few hand-made seeds.
# Each target with the parser it feeds (a build without that part, such as a cross build of the
# device-free parts, leaves its target out).
fuzz_targets = {
  'pcapng': [firmware_host_dep],
  'candump': [firmware_host_dep],
  'canopen_frames': [firmware_host_dep],
  'sdo': [firmware_host_dep],
}
if is_variable('host_chain_dep')
  fuzz_targets += {'robot_toml': [host_chain_dep]}
endif
if is_variable('host_models_dep')
  fuzz_targets += {'model_json': [host_models_dep], 'ply': [host_models_dep]}
endif
if is_variable('openni2_enabled') and openni2_enabled
  fuzz_targets += {'png': [fixture_files_dep, firmware_host_dep], 'fixture_folder': [fixture_files_dep, firmware_host_dep]}
endif

foreach name, deps : fuzz_targets
  if fuzzing
    executable('fuzz_' + name, name + '.cpp', dependencies: deps, link_args: '-fsanitize=fuzzer')
  elif gtest_dep.found()
    replay = executable('replay_' + name, name + '.cpp', 'replay_main.cpp', dependencies: deps)
    test('fuzz_regressions_' + name, replay, args: [meson.current_source_dir() / 'regressions' / name],
      suite: 'fuzz_regressions', timeout: 120)
  endif
endforeach
