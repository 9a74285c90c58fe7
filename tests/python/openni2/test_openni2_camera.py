"""The Kinect path through OpenNI2: the project's fixture driver, OpenNI2Camera, and .oni record
and replay through OpenNI2's own file driver, each compared with the fixture pixel for pixel.

Every run goes through with_fixture_driver.sh, so OpenNI2 loads the built driver from a private mount
namespace and the system's OpenNI.ini is left alone.
"""
import numpy as np
import pytest

from amb_harness.runs.openni import crc_of, fixture_uri, matches_fixture, probe, record


def dumped(folder, i):
    depth = np.fromfile(folder / f"{i:06d}.depth", dtype="<u2").reshape(480, 640)
    rgb = np.fromfile(folder / f"{i:06d}.rgb", dtype=np.uint8).reshape(480, 640, 3)
    return depth, rgb


def assert_same_frames(dump, pictures):
    for i, (depth, rgb) in enumerate(pictures):
        got_depth, got_rgb = dumped(dump, i)
        np.testing.assert_array_equal(got_depth, depth, err_msg=f"depth of frame {i}")
        np.testing.assert_array_equal(got_rgb, rgb, err_msg=f"colour of frame {i}")


def test_the_fixture_driver_serves_every_frame_exactly_at_its_time(tools, make_fixture, tmp_path):
    folder, pictures, times = make_fixture(frames=6)
    dump = tmp_path / "dump"
    dump.mkdir()
    report = probe(tools, fixture_uri(folder), dump=dump)
    assert [f["index"] for f in report["frames"]] == [1, 2, 3, 4, 5, 6]
    assert [f["time_s"] for f in report["frames"]] == pytest.approx(times, abs=1e-6)
    assert report["dropped"] == 0
    assert_same_frames(dump, pictures)
    # The end of the fixture is an error that says so, not a hang or a timeout.
    assert report["end_code"] == "not_found"
    assert report["end_message"] == "the recording ended after frame 6"


def test_intrinsics_come_back_from_the_fields_of_view(tools, make_fixture):
    folder, _, _ = make_fixture(frames=1)
    k = probe(tools, fixture_uri(folder))["intrinsics"]
    assert k["fx"] == pytest.approx(525.0, abs=1e-3)
    assert k["fy"] == pytest.approx(520.0, abs=1e-3)
    assert (k["cx"], k["cy"]) == (319.5, 239.5)


def test_recorded_oni_replays_identical_to_the_fixture(tools, make_fixture, tmp_path):
    folder, pictures, times = make_fixture(frames=8)
    oni = tmp_path / "out.oni"
    recorded = record(tools, fixture_uri(folder), oni)
    assert recorded.returncode == 0, recorded.stderr
    assert "recorded 8 frames (0 dropped)" in recorded.stdout
    dump = tmp_path / "dump"
    dump.mkdir()
    replay = probe(tools, str(oni), dump=dump)
    assert matches_fixture(replay, [crc_of(d, c) for d, c in pictures], times)
    assert_same_frames(dump, pictures)
    assert replay["end_message"] == "the recording ended after frame 8"


def test_a_frame_ending_on_a_run_of_equal_depths_replays_exactly(tools, make_fixture, tmp_path):
    # The end that OpenNI2's 16z depth codec gets wrong on its own: a jump, 28 equal depths (14 pairs) and
    # one small step; the driver's guard pixel keeps it exact.
    def run_then_step(i, depth):
        depth[-1, -30:-1] = 1000
        depth[-1, -1] = 1002
    folder, pictures, times = make_fixture(frames=2, edit=run_then_step)
    oni = tmp_path / "run.oni"
    assert record(tools, fixture_uri(folder), oni).returncode == 0
    dump = tmp_path / "dump"
    dump.mkdir()
    assert len(probe(tools, str(oni), dump=dump)["frames"]) == 2
    assert_same_frames(dump, pictures)


def test_lossy_colour_stays_within_jpeg_and_depth_stays_exact(tools, make_fixture, tmp_path):
    folder, pictures, _ = make_fixture(frames=3)
    oni = tmp_path / "lossy.oni"
    assert record(tools, fixture_uri(folder), oni, "--lossy-colour").returncode == 0
    dump = tmp_path / "dump"
    dump.mkdir()
    assert len(probe(tools, str(oni), dump=dump)["frames"]) == 3
    for i, (depth, rgb) in enumerate(pictures):
        got_depth, got_rgb = dumped(dump, i)
        np.testing.assert_array_equal(got_depth, depth)
        # The smooth red and green ramps survive JPEG; the blue channel is noise and is left out.
        error = np.abs(got_rgb[..., :2].astype(int) - rgb[..., :2].astype(int))
        assert 0 < error.mean() < 8.0


def test_real_time_playback_accounts_for_every_frame(tools, make_fixture):
    folder, _, _ = make_fixture(frames=10)
    report = probe(tools, fixture_uri(folder), speed=1.0)
    indices = [f["index"] for f in report["frames"]]
    assert indices == sorted(indices) and indices[-1] == 10
    assert len(indices) + report["dropped"] == 10 - (indices[0] - 1)


def test_the_camera_adds_no_allocation_per_frame_to_openni2s_own(tools, make_fixture):
    folder, _, _ = make_fixture(frames=40)
    camera = probe(tools, fixture_uri(folder))
    bare = probe(tools, fixture_uri(folder), bare=True)
    assert camera["counted_frames"] == bare["counted_frames"] == 37
    # One allocation of the camera's own per frame would add 37; OpenNI2's threads blur the count by a few.
    assert abs(camera["allocations"] - bare["allocations"]) <= 8, (camera["allocations"], bare["allocations"])


def test_a_missing_or_bad_fixture_is_named(tools, make_fixture, tmp_path):
    report = probe(tools, fixture_uri(tmp_path / "nowhere"))
    assert report["end_code"] == "not_found"
    assert "does not exist" in report["end_message"] and "nowhere" in report["end_message"]

    folder, _, _ = make_fixture(frames=2)
    (folder / "frames" / "000001.rgb.png").unlink()
    report = probe(tools, fixture_uri(folder))
    assert report["end_code"] == "not_found"
    assert "frames/000001.rgb.png" in report["end_message"]

    result = record(tools, fixture_uri(tmp_path / "nowhere"), tmp_path / "x.oni")
    assert result.returncode == 1
    assert "does not exist" in result.stderr


def test_a_stream_that_stops_mid_run_is_an_error_naming_the_frame(tools, make_fixture):
    folder, _, _ = make_fixture(frames=6)
    damaged = folder / "frames" / "000004.depth.png"
    damaged.write_bytes(damaged.read_bytes()[:200])  # the header is intact, the image data is cut short
    report = probe(tools, fixture_uri(folder))
    assert len(report["frames"]) == 4
    assert report["end_code"] == "device_error"
    assert report["end_message"].startswith("the camera stopped with an error after frame 4: ")
    assert "000004.depth.png" in report["end_message"]


def test_depth_beyond_the_kinects_range_stops_the_stream(tools, make_fixture):
    from PIL import Image
    folder, pictures, _ = make_fixture(frames=3)
    depth = pictures[1][0].copy()
    depth[7, 9] = 12000
    Image.fromarray(depth).save(folder / "frames" / "000001.depth.png")
    report = probe(tools, fixture_uri(folder))
    assert len(report["frames"]) == 1
    assert "12000 mm at pixel (9, 7), beyond the Kinect's 10000 mm" in report["end_message"]


@pytest.mark.parametrize("cut", [0, 1000, None])
def test_a_corrupt_oni_is_a_clear_error(tools, make_fixture, tmp_path, cut):
    oni = tmp_path / "bad.oni"
    if cut is None:
        oni.write_bytes(b"this is not a recording" * 100)
    else:
        folder, _, _ = make_fixture(frames=2)
        good = tmp_path / "good.oni"
        assert record(tools, fixture_uri(folder), good).returncode == 0
        oni.write_bytes(good.read_bytes()[:cut])
    report = probe(tools, str(oni))
    assert report["frames"] == []
    assert report["end_code"] in ("not_found", "invalid_argument", "device_error")
    assert report["end_message"]
