"""A description of the machine a measurement ran on, for the "machine" field of eval and bench output."""
import os
import platform

from amb_harness.support.core import amb_core


def cpu_model():
    try:
        with open("/proc/cpuinfo", encoding="utf-8") as cpuinfo:
            for line in cpuinfo:
                if line.startswith("model name"):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or "unknown"


def describe():
    info = {"cpu": cpu_model(), "cores": os.cpu_count(), "arch": platform.machine(),
            "os": platform.platform(), "python": platform.python_version()}
    try:
        info["libcore"] = amb_core.version()
    except ImportError:
        info["libcore"] = None
    return info
