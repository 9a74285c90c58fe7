# Sec. 4.2.1-4.2.2: LocateHandWithWave and CentreHand over a small image world (GoogleTest).
hand_finding_tests = executable('hand_finding_tests',
  'test_hand_finding.cpp',
  dependencies: [host_behaviours_dep, gtest_dep])
test('hand_finding', hand_finding_tests, protocol: 'gtest', timeout: 600)
