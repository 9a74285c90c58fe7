"""amb bench footprint's code sizes: its reading of readelf's section table agrees with binutils' size."""
import subprocess

import pytest

from amb_harness.benches.footprint import section_sizes


def test_the_section_sizes_add_up_to_what_size_reports(build_dir):
    library = build_dir / "libcore" / "libambcore.so"
    if not library.exists():
        pytest.fail(f"{library} was not built")
    # size's Berkeley format: text holds every read-only allocated section (code and constants alike).
    text, data, bss = map(int, subprocess.run(["size", str(library)], capture_output=True, text=True,
                                              check=True).stdout.splitlines()[1].split()[:3])
    sizes = section_sizes(library)
    assert sizes["text_bytes"] > 0 and sizes["rodata_bytes"] > 0
    assert sizes["text_bytes"] + sizes["rodata_bytes"] == text
    assert sizes["data_bytes"] == data
    assert sizes["bss_bytes"] == bss
