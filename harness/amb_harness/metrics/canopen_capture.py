"""A real EPOS capture (../shared/data/epos_capture) decoded by amb-host against Wireshark's decoding of it, frame
by frame."""
import re
import subprocess
from pathlib import Path

from amb_harness.support.paths import SHARED_DATA, amb_host

CAPTURE = SHARED_DATA / "epos_capture" / "canopen_ok.pcapng"
WIRESHARK_TEXT = SHARED_DATA / "epos_capture" / "canopen_ok.wireshark.txt"


def parse_wireshark(path=WIRESHARK_TEXT):
    """Wireshark's dissection text as one dict per frame: cob_id, type, node, command, index, sub, data."""
    frames, frame = [], None
    for line in Path(path).read_text().splitlines():
        if m := re.match(r"^Frame (\d+): ", line):
            frame = {"frame": int(m.group(1))}
            frames.append(frame)
        elif frame is None:
            continue
        elif m := re.search(r"COB-ID: (0x[0-9a-f]+)", line):
            frame["cob_id"] = int(m.group(1), 16)
        elif m := re.search(r"Node-ID: (0x[0-9a-f]+)", line):
            frame["node"] = int(m.group(1), 16)
        elif m := re.match(r"^\s+Type: (.+)$", line):
            frame["type"] = m.group(1).strip()
        elif m := re.search(r"SDO command byte: 0x[0-9a-f]+, (?:Client|Server) command specifier: ([^,]+)", line):
            frame["command"] = m.group(1).strip()
        elif m := re.search(r"OD main-index: .*\((0x[0-9a-f]+)\)", line):
            frame["index"] = int(m.group(1), 16)
        elif m := re.search(r"OD sub-index: (0x[0-9a-f]+)", line):
            frame["sub"] = int(m.group(1), 16)
        elif m := re.match(r"^\s+(?:Data|Reserved): ([0-9a-f]+)$", line):
            frame["data"] = m.group(1)
    return frames


def decode_with_amb_host(capture=CAPTURE):
    """`amb-host can decode` of the capture, one dict per frame with the same keys as parse_wireshark."""
    result = subprocess.run([str(amb_host()), "can", "decode", str(capture)], capture_output=True, text=True, check=True)
    lines = result.stdout.splitlines()
    header = lines[0].split("\t")
    frames = []
    for line in lines[1:]:
        row = dict(zip(header, line.split("\t")))
        frame = {"frame": int(row["frame"]), "cob_id": int(row["cob_id"], 16), "type": row["type"],
                 "node": int(row["node"]), "command": row["command"], "data": row["data"],
                 "description": row["description"]}
        if row["index"]:
            frame["index"], frame["sub"] = int(row["index"], 16), int(row["sub"], 16)
        frames.append(frame)
    return frames


def compare_with_wireshark(ours, theirs):
    """(matching frames, list of (frame, key, ours, theirs) differences)."""
    differences = []
    if len(ours) != len(theirs):
        differences.append((0, "frame count", len(ours), len(theirs)))
    matched = 0
    for mine, reference in zip(ours, theirs):
        wrong = [(reference["frame"], k, mine.get(k), v) for k, v in reference.items() if mine.get(k) != v]
        differences += wrong
        matched += not wrong
    return matched, differences
