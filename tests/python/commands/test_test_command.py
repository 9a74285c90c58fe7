"""amb test lists every skipped test with its reason and counts them, and a CI run (CI=true) fails on a skip
for something the project installs: here amb_core, made unimportable by a plugin that breaks its import."""
import os
import subprocess
import sys

from amb_harness.support.paths import ROOT
from amb_harness.support.skips import Skip, ci_failures

BREAK_AMB_CORE = '''import sys


class NoAmbCore:
    """A meta path finder that refuses amb_core, as a broken install would."""
    def find_spec(self, name, path=None, target=None):
        if name == "amb_core":
            raise ModuleNotFoundError("amb_core is broken for this test", name=name)
        return None


sys.meta_path.insert(0, NoAmbCore())
sys.modules.pop("amb_core", None)
'''


def amb_test(tmp_path, ci):
    (tmp_path / "break_amb_core.py").write_text(BREAK_AMB_CORE)
    env = dict(os.environ, PYTHONPATH=str(tmp_path), CI="true" if ci else "false")
    return subprocess.run([sys.executable, "-m", "amb_harness", "test", "--python-only", "--", "-p", "break_amb_core",
                           "-p", "no:cacheprovider", "tests/python/libcore/test_bindings.py",
                           "tests/python/evals/test_hand_model_metrics.py::test_distance_to_a_disc_is_along_its_normal_inside_and_to_its_rim_outside"],
                          cwd=ROOT, env=env, capture_output=True, text=True, timeout=600)


def test_a_skip_is_listed_with_its_reason_and_counted(tmp_path):
    result = amb_test(tmp_path, ci=False)
    assert result.returncode == 0, result.stderr
    assert "amb: skipped tests.python.libcore.test_bindings: the pybind11 module is built by ./amb test" in result.stderr
    assert "amb: 1 tests skipped" in result.stderr


def test_a_ci_run_fails_when_amb_core_is_missing(tmp_path):
    result = amb_test(tmp_path, ci=True)
    assert result.returncode == 1
    assert "skipped for what the project installs" in result.stderr
    assert "the pybind11 module is built by ./amb test" in result.stderr.splitlines()[-1]


def test_ci_allows_only_skips_for_the_kernel_and_the_shared_data():
    allowed = [Skip("SocketPairAndVcan/CanBusTransports.CarryFramesBothWays/vcan0", "needs a real CAN socket: this kernel has no AF_CAN"),
               Skip("test_devices::test_real_socketcan", "the kernel here has no vcan0 (ip link add vcan0 type vcan)"),
               Skip("test_bunny", "the shared real data folder /data is absent; these tests need it")]
    refused = [Skip("test_openni2", "the build has no OpenNI2 fixture driver or openni2_probe"),
               Skip("test_flow", "the real texture is unavailable: opencv-doc is not installed")]
    assert ci_failures(allowed + refused) == refused
