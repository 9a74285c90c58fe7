"""The tests a run skipped, read from JUnit XML reports (meson's for the C++ suites, pytest's), and which of
them a CI run allows: only a skip for what the machine's kernel lacks (AF_CAN, vcan) or for the shared real
data being absent. A skip for anything the project installs itself (amb_core, OpenNI2, OpenCV's samples,
FLANN, MuJoCo, python-canopen ...) means the set-up is broken, and fails a CI run."""
import re
import xml.etree.ElementTree as ElementTree
from dataclasses import dataclass

ALLOWED_IN_CI = (
    ("the kernel has no SocketCAN or vcan", re.compile(r"\bAF_CAN\b|\bvcan\d*\b")),
    ("the shared real data is absent", re.compile(r"\bshared\b.*\babsent\b", re.S)),
)


@dataclass(frozen=True)
class Skip:
    test: str    # suite.case (C++) or module::test (pytest)
    reason: str

    def allowed_in_ci(self):
        return any(pattern.search(self.reason) for _, pattern in ALLOWED_IN_CI)


def read_skips(report_path):
    """The skipped test cases of a JUnit XML report, with their reasons (pytest's "file:line: " prefix and
    GoogleTest's "file:line" first line left out)."""
    root = ElementTree.parse(report_path).getroot()
    skips = []
    for case in root.iter("testcase"):
        skipped = case.find("skipped")
        if skipped is None:
            continue
        # pytest writes a module skipped at collection as ('file', line, 'Skipped: reason') in the text (and
        # "collection skipped" as the message), a test skipped as "file:line: reason"; GoogleTest (through
        # meson) as "file:line" and the reason on the next line.
        message = (skipped.text or skipped.get("message") or "").strip()
        collected = re.fullmatch(r"\('.*', \d+, '(?:Skipped: )?(.*)'\)", message, re.S)
        message = collected.group(1) if collected else re.sub(r"^\S+:\d+(: |\n)", "", message)
        name = ".".join(p for p in (case.get("classname"), case.get("name")) if p)
        skips.append(Skip(name, " ".join(message.split())))
    return skips


def ci_failures(skips):
    """The skips a CI run must not have."""
    return [s for s in skips if not s.allowed_in_ci()]
