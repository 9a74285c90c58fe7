# firmware_host/chain: the behaviours' settings, the models folder and the layers' files.
chain_tests = executable('chain_tests',
  'test_behaviour_settings.cpp',
  'test_models_folder.cpp',
  include_directories: include_directories('../../support'),
  dependencies: [host_chain_dep, gtest_dep])
test('chain', chain_tests, protocol: 'gtest', timeout: 120)
