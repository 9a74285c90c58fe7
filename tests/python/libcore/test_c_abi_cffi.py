"""amb.h is plain C: cffi parses the preprocessed header and calls the shared library through it.

cffi's parser knows the standard C types but not system headers, so the header is preprocessed with
empty stand-ins for <stddef.h> and <stdint.h>; a C++ construct or a missing declaration fails here.
Integer #defines vanish in preprocessing, so they are declared to cffi as the headers spell them.
"""
import re
import subprocess

import cffi
import numpy as np
import pytest


@pytest.fixture(scope="module")
def c_abi(build_dir, repo_root, tmp_path_factory):
    stand_ins = tmp_path_factory.mktemp("std_headers")
    for name in ("stddef.h", "stdint.h"):
        (stand_ins / name).write_text("")
    header = subprocess.run(
        ["cc", "-E", "-P", "-std=c11", "-nostdinc", f"-I{stand_ins}",
         f"-I{repo_root / 'libcore' / 'include'}", str(repo_root / "libcore/include/amb/amb.h")],
        check=True, capture_output=True, text=True).stdout
    constants = "".join(
        f"#define {name} {value}\n"
        for path in sorted((repo_root / "libcore/include/amb").glob("*.h"))
        for name, value in re.findall(r"^#define (AMB_[A-Z0-9_]+) (\d+)$", path.read_text(), re.M))
    ffi = cffi.FFI()
    ffi.cdef(header + constants)
    library = sorted((build_dir / "libcore").glob("libambcore.so*"))[0]
    return ffi, ffi.dlopen(str(library))


def test_version_and_status_names(c_abi):
    ffi, lib = c_abi
    assert lib.amb_version() == (0 << 16) | (1 << 8) | 0
    assert ffi.string(lib.amb_version_string()) == b"0.1.0"
    assert ffi.string(lib.amb_status_name(lib.AMB_E_CAPACITY)) == b"AMB_E_CAPACITY"


def test_a_component_lives_in_memory_the_caller_provides(c_abi):
    ffi, lib = c_abi
    config = ffi.new("amb_cloud_config *", {
        "max_points": 4, "camera": {"fx": 525.0, "fy": 525.0, "cx": 319.5, "cy": 239.5,
                                    "width": 640, "height": 480},
        "min_depth_m": 0.4, "max_depth_m": 4.0})
    bytes_required = lib.amb_cloud_bytes_required(config)
    assert bytes_required > 0
    raw = ffi.new("char[]", bytes_required + lib.AMB_ALIGNMENT)
    offset = (-int(ffi.cast("uintptr_t", raw))) % lib.AMB_ALIGNMENT
    handle = ffi.new("amb_cloud **")
    assert lib.amb_cloud_init(raw + offset, bytes_required, config, handle) == lib.AMB_OK

    depth = np.zeros((480, 640), np.uint16)
    depth[240, 320] = 1500
    image = ffi.new("amb_depth_image *", {"depth_mm": ffi.cast("const uint16_t *", depth.ctypes.data),
                                          "width": 640, "height": 480, "stride": 640})
    assert lib.amb_cloud_from_depth(handle[0], image) == lib.AMB_OK
    assert lib.amb_cloud_size(handle[0]) == 1
    x, y, z = (lib.amb_cloud_points(handle[0])[i] for i in range(3))
    assert (x, y, z) == pytest.approx((0.5 * 1.5 / 525.0, 0.5 * 1.5 / 525.0, 1.5), abs=1e-6)

    depth[:, :] = 1000  # 307200 points in a cloud with room for 4
    assert lib.amb_cloud_from_depth(handle[0], image) == lib.AMB_E_CAPACITY
    assert b"max_points 4" in ffi.string(lib.amb_cloud_last_error(handle[0]))
    assert lib.amb_cloud_size(handle[0]) == 1


def test_bad_config_is_explained(c_abi):
    ffi, lib = c_abi
    config = ffi.new("amb_cloud_config *", {"max_points": 10, "camera": {"fx": 525.0, "fy": 525.0,
                     "width": 640, "height": 480}, "min_depth_m": 2.0, "max_depth_m": 1.0})
    text = ffi.new("char[]", lib.AMB_ERROR_TEXT_BYTES)
    assert lib.amb_cloud_check_config(config, text, lib.AMB_ERROR_TEXT_BYTES) == lib.AMB_E_INVALID_ARGUMENT
    assert b"depth range" in ffi.string(text)
    assert lib.amb_cloud_bytes_required(config) == 0
